// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Reading input files and writing output files safely, for every command and the studio.
// Errors are InputError naming `field` and the path: a bad path is bad input (exit 2), not an
// internal failure.

#include <cstddef>
#include <string>
#include <vector>

namespace dualcrane {

// The whole of a regular file of at most max_bytes. Refuses, without blocking and without
// reading it, anything else: a FIFO (whose open would wait for a writer), a device (/dev/zero
// would be read until memory ran out), a directory; and a file larger than max_bytes, by its
// size before reading (and by what it holds if it grows meanwhile). `what` names the file in
// messages ("config file").
std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& field, const std::string& what);

// Where an output may go.
struct OutputFile {
  std::string field = "output";     // named in errors: "--csv", ...
  std::vector<std::string> inputs;  // files the run reads; never overwritten
};

// Throws InputError(o.field) unless `path` names a new file in an existing directory or an
// existing regular file (a symbolic link counts as the file it names) that is none of
// o.inputs (same device and inode, so hard links and other spellings are caught). Never a
// device node, FIFO, socket or directory. It creates and removes a file in the target's
// directory to know that writing there works. Call it before a long computation so a bad
// output path is refused at once; write_file_atomically checks again.
void check_output_file(const std::string& path, const OutputFile& o = {});

// Writes atomically: a temporary file in the target's directory, flushed, then renamed over
// the target (whose permissions it keeps), so readers see the old or the new contents, never a
// mixture, and a failure leaves the old file and no temporary behind. Checks `path` as
// check_output_file does, again just before the rename. Throws InputError(o.field).
void write_file_atomically(const std::string& path, const std::string& contents,
                           const OutputFile& o = {});

}  // namespace dualcrane
