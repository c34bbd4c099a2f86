# The version and the plugin ABI are fixed at configure time (framework/.../version.hpp.in); the
# git commit is stamped at build time (cmake/WriteGitCommit.cmake), so that it follows new commits
# in a configured build tree.
# Bumped whenever a public header changes in a way that breaks compiled plugins.
# 2: Observer and PhysicsModule gained the checkpoint functions (resumable, write_checkpoint,
# read_checkpoint), which change their virtual tables.
# 3: SnapshotView became a class whose arrays are behind accessors that refuse data not
# requested, and carries the physics' ModelView; RunInfo holds that model instead of the scene;
# PhysicsModule gained model(); ComponentInfo gained requires_force_terms.
set(THICKET_PLUGIN_ABI 3)
