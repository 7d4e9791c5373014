// atomic_file.hpp: the one way furlab writes a file, so that it is never half-written
// and never writes where it did not mean to. The bytes go to a temporary file in the
// same folder (named "<target>.tmp-<pid>-XXXXXX", so a leftover is recognisable), are
// flushed and synced, and the temporary is renamed over the target. Any failure leaves
// the previous file as it was and says why, naming the file (escaped, io/printable.hpp).
// - Only regular files are written: a FIFO, a device (/dev/null, even as root), a
//   directory or a socket as the target is refused with a message.
// - A symlink is followed: the file it points to is replaced atomically and the link
//   stays (a preset kept in a dotfiles folder and linked in stays linked). A dangling
//   link is refused.
// - An existing file keeps its permission bits (a 0600 preset stays 0600); a new one
//   gets 0666 less the umask, as any program's new file does.
// - Temporaries left by a process that was killed mid-write (kill -9 skips every
//   clean-up) are removed by the next write into that folder, once their process is
//   gone.
// It does not decide which files may be written (commands refuse to overwrite their
// own inputs themselves).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace furlab {

// `fail_after_bytes` makes the write fail after that many bytes (tests only).
bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error,
                           size_t fail_after_bytes = static_cast<size_t>(-1));

// Whether write_file_atomically could write `path`: false with its error when the
// target is not a regular file, a dangling symlink, or in a folder that does not
// exist. For commands that render long before they write (a turntable to a FIFO was
// refused only after every frame had been drawn).
bool check_write_target(const std::string& path, std::string& error);

// Removes the temporaries in `dir` whose writing process no longer runs; returns how
// many. write_file_atomically calls it; exposed for tests.
int remove_stale_temporaries(const std::string& dir);

}  // namespace furlab
