# The version and the plugin ABI are fixed at configure time (framework/.../version.hpp.in); the
# git commit is stamped at build time (cmake/WriteGitCommit.cmake), so that it follows new commits
# in a configured build tree.
# Bumped whenever a public header changes in a way that breaks compiled plugins.
set(THICKET_PLUGIN_ABI 1)
