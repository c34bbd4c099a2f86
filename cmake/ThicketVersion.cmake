# The version and the plugin ABI are fixed at configure time (framework/.../version.hpp.in); the
# git commit is stamped at build time (cmake/WriteGitCommit.cmake), so that it follows new commits
# in a configured build tree.
# Bumped whenever a public header changes in a way that breaks compiled plugins.
# 2: Observer and PhysicsModule gained the checkpoint functions (resumable, write_checkpoint,
# read_checkpoint), which change their virtual tables.
set(THICKET_PLUGIN_ABI 2)
