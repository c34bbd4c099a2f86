// An ordinary shared object that exports none of the plugin entry points.
extern "C" __attribute__((visibility("default"))) int fixture_answer() { return 42; }
