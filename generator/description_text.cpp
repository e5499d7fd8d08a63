// description_text.cpp — reading a file's text and checking that it is text.
#include "description_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "diagnostic.hpp"

namespace mechgen::loader {

namespace {

Mark position_in(const std::string& file, const std::string& text, std::size_t offset) {
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
  auto newline = text.rfind('\n', offset == 0 ? std::string::npos : offset - 1);
  std::size_t line_start = (offset == 0 || newline == std::string::npos) ? 0 : newline + 1;
  return {file, line, static_cast<int>(offset - line_start) + 1};
}

}  // namespace

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// yaml-cpp reads invalid UTF-8 or binary junk as something (a UTF-16 file, a scalar of
// garbage); refuse it first, at the first bad byte.
void check_text(const std::string& file, const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
        throw DescriptionError(
            position_in(file, text, i),
            "file contains the control character " + hex_byte(c) + "; is it a binary file?");
      ++i;
      continue;
    }
    // Length and smallest code point of the sequence (no overlong forms, no surrogates).
    std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    bool ok = n != 0 && c <= 0xF4 && i + n <= text.size();
    char32_t code = ok ? (c & (0x7F >> n)) : 0;
    for (std::size_t k = 1; ok && k < n; ++k) {
      auto d = static_cast<unsigned char>(text[i + k]);
      ok = (d & 0xC0) == 0x80;
      code = (code << 6) | (d & 0x3F);
    }
    ok = ok && !(n == 3 && code < 0x800) && !(n == 4 && (code < 0x10000 || code > 0x10FFFF)) &&
         !(code >= 0xD800 && code <= 0xDFFF);
    if (!ok)
      throw DescriptionError(position_in(file, text, i),
                             "file is not UTF-8 text (invalid byte " + hex_byte(c) + ")");
    i += n;
  }
}

namespace {

// Descriptions and part files are at most this large, checked before they are read: about 5000
// times the project's largest description (3.3 kB), and a bound on what a file can make the
// loader do.
constexpr std::size_t kMaxFileSize = std::size_t{16} << 20;

std::string file_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "of an unknown kind";
}

std::string too_large(std::uintmax_t size) {
  return "is larger than the limit of " + std::to_string(kMaxFileSize >> 20) + " MiB (" +
         std::to_string(size) + " bytes)";
}

}  // namespace

// A description or a part file must be a regular file: a FIFO would wait for a writer and
// /dev/zero never ends. Its size is checked with fstat before reading, and at most one byte more
// than the limit is read (it may grow meanwhile). O_NONBLOCK: opening a FIFO would block too.
FileText read_text_file(const std::string& path) {
  FileText r;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    r.problem = std::strerror(errno);
    return r;
  }
  r.opened = true;
  const struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    r.problem = std::string("cannot be examined (") + std::strerror(errno) + ")";
  } else if (S_ISDIR(st.st_mode)) {
    r.problem = "is a directory";
  } else if (!S_ISREG(st.st_mode)) {
    r.problem = "is not a regular file (it is " + file_kind(st.st_mode) + ")";
  } else if (static_cast<std::uintmax_t>(st.st_size) > kMaxFileSize) {
    r.problem = too_large(static_cast<std::uintmax_t>(st.st_size));
  } else {
    std::string text;
    char buffer[1 << 16];
    while (text.size() <= kMaxFileSize) {
      const ssize_t n = ::read(fd, buffer, std::min(sizeof buffer, kMaxFileSize + 1 - text.size()));
      if (n == 0) return {std::move(text), true, ""};
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        r.problem = std::string("cannot be read (") + std::strerror(errno) + ")";
        return r;
      }
      text.append(buffer, static_cast<std::size_t>(n));
    }
    r.problem = too_large(text.size());
  }
  return r;
}

}  // namespace mechgen::loader
