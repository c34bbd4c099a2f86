#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace thicket::app {

// A file a command reads, named by what it is to the command ("the scene", "the run file").
struct CommandInput {
  std::string path;
  std::string role;
};

// Throws (a message that names the file and why) unless `target`, the file a command was asked
// to write as `role` ("the summary", "the export"), may be written: it must not be one of the
// command's inputs (the same file under any name), and it must not exist unless `overwrite`.
void check_writable_output(const std::string& target, std::string_view role, bool overwrite,
                           const std::vector<CommandInput>& inputs);

// Writes `text` to `path` through a file beside it that takes the name only once it is complete,
// so that a failed write (a full disk, a missing folder) leaves whatever was at `path` as it was.
// Throws with the reason on failure.
void write_file_whole(const std::string& path, std::string_view text);

}  // namespace thicket::app
