// Creating output files. No file is ever written through a symbolic link: a
// link planted in the output folder under an output file's name (or its
// temporary ".tmp" name) is replaced by the new file, never followed, so a
// run cannot be made to overwrite a file outside its folder. Every writer and
// the kernel's own files (summary.json, study.csv) go through these.
#pragma once
#include <cstdio>
#include <string>

namespace ovoid {

// A new, empty file at `path`, open for writing ("wb"): whatever was there
// under that name (a file of an earlier run, a link) is removed first, and the
// file is created exclusively without following links, so a link planted in
// between is refused rather than followed. Throws RunError naming the file.
std::FILE* create_output_file(const std::string& path);

// `path` open for appending: refused (RunError) when it is a symbolic link
// or not there.
std::FILE* append_output_file(const std::string& path);

// Replaces `path` with `content` atomically: written to "<path>.tmp" (made by
// create_output_file) and renamed over `path`, so a reader or a killed run
// sees the old or the new complete file. `durable`: the data reach the disk
// (fsync) before the rename, and the rename itself after it, so a machine
// that stops at any moment keeps a complete file under the name (checkpoints).
void replace_file_atomically(const std::string& path, const std::string& content, bool durable = false);

}  // namespace ovoid
