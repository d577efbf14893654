#pragma once
/// Atomic output: every file skyleaf writes goes to a temporary name in the same
/// directory and is renamed into place, so a killed job leaves no half file.
#include <functional>
#include <string>

namespace skyleaf {

/// Calls `write(temporary_path)`, which must create the file at that path, then
/// fsyncs and renames it to `path`. On any exception the temporary is removed and
/// the exception propagates: `path` is then untouched (an older file there stays
/// whole). Throws IoError naming `path` when the fsync or the rename fails.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temporary_path)>& write);

/// Writes `contents` to `path` atomically. Throws IoError naming `path` and the system's
/// reason (disk full, file too large, ...) when a write, the close or the rename fails.
void write_text_atomically(const std::string& path, const std::string& contents);

/// Creates `dir` and its parents if missing. Throws IoError on failure.
void make_directories(const std::string& dir);

/// Checks, creating nothing, that `dir` could be made and written into: the nearest
/// existing ancestor of `dir` (or `dir` itself) must be a directory this process may
/// write in (not on a read-only file system). Throws IoError naming `dir` and the
/// culprit otherwise. Commands call it before long work, so a bad -o fails at once.
void check_output_directory(const std::string& dir);

}  // namespace skyleaf
