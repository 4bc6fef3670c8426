#pragma once
/// @file file_output.hpp
/// @brief Writing output files so that a failure is reported, naming the file, and an
/// interrupted write never leaves a file that looks complete.

#include <functional>
#include <iosfwd>
#include <string>

namespace bitsim::core {

/// Writes `path` (truncating it) with `fill`, and has it on disk before returning (fsync), so
/// that a rename publishing it never publishes a file a crash of the machine would leave empty.
/// @throw RunError "<path>: cannot create file: <reason>" or "...: cannot write file: ...".
void write_file(const std::string& path, const std::function<void(std::ostream&)>& fill);

/// Has the written file `path` on disk (fsync).
/// @throw RunError "<path>: cannot write file to disk: <reason>".
void sync_to_disk(const std::string& path);

/// Writes `path` + ".partial" with `fill`, then renames it onto `path` in one step (POSIX
/// rename), so a reader sees the older file or the new one whole, never a part.
/// @throw RunError naming the file; the ".partial" file is removed on failure.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

}  // namespace bitsim::core
