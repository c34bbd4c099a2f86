// Calls a function no library defines: a MODULE links fine on Linux, and only an immediate
// (RTLD_NOW) load reports the missing symbol, at load time instead of mid-run.
extern "C" void thicket_fixture_function_nobody_defines();

extern "C" __attribute__((visibility("default"))) void fixture_call_missing() {
  thicket_fixture_function_nobody_defines();
}
