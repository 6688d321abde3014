#include "read_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <utility>
#include <vector>

#include "sixdof/c3d.h"
#include "sixdof/reader.h"

namespace sixdof::cli {

namespace {

// A C3D's parameter section starts within its first 255 blocks: this many bytes say whether a
// file is one (sixdof::is_c3d).
constexpr size_t kC3dProbe = 255 * 512 + 4;

int read_c3d(const std::string& path, std::FILE* f, std::vector<char> data, std::vector<Part>* out) {
  std::vector<char> buf(1 << 20);
  for (size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;) data.insert(data.end(), buf.data(), buf.data() + n);
  if (std::ferror(f)) {
    std::cerr << "sixdof: cannot read '" << path << "'\n";
    return 1;
  }
  C3dResult r = parse_c3d(data.data(), data.size());
  if (r.error) {
    std::cerr << path << ": " << r.error.message << "\n";
    return 2;
  }
  for (C3dPart& part : r.c3d.parts()) out->push_back(Part{part.suffix, std::move(*part.capture)});
  return 0;
}

}  // namespace

int read_parts(const std::string& path, std::vector<Part>* out, bool* c3d) {
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) {
    std::cerr << "sixdof: cannot open '" << path << "': " << std::strerror(errno) << "\n";
    return 1;
  }
  // A regular file's size is certain: the reader reserves its columns from it.
  sixdof::ReaderOptions options;
  if (f != stdin) {
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) options.size_hint = static_cast<uint64_t>(st.st_size);
  }
  std::vector<char> head(kC3dProbe);
  size_t got = 0;
  for (size_t n; got < head.size() && (n = std::fread(head.data() + got, 1, head.size() - got, f)) > 0;) got += n;
  head.resize(got);
  if (c3d) *c3d = false;
  if (starts_like_c3d(head.data(), head.size())) {
    if (c3d) *c3d = true;
    const int rc = read_c3d(path, f, std::move(head), out);
    if (f != stdin) std::fclose(f);
    return rc;
  }
  sixdof::Reader reader(options);
  bool ok = reader.feed(head.data(), head.size());
  std::vector<char> buf(1 << 20);
  while (ok) {
    const size_t n = std::fread(buf.data(), 1, buf.size(), f);
    if (n == 0) break;
    ok = reader.feed(buf.data(), n);
  }
  const bool io_error = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (io_error) {
    std::cerr << "sixdof: cannot read '" << path << "'\n";
    return 1;
  }
  if (ok) ok = reader.finish();
  if (!ok) {
    std::cerr << path << ": " << reader.error().message << "\n";
    return 2;
  }
  out->push_back(Part{"", reader.take()});
  return 0;
}

int read_files(const std::vector<std::string>& paths, std::vector<std::string>* names, std::vector<Capture>* captures) {
  for (const std::string& path : paths) {
    std::vector<Part> parts;
    if (int rc = read_parts(path, &parts)) return rc;
    for (Part& part : parts) {
      names->push_back(part.suffix.empty() ? path : path + ":" + part.suffix);
      captures->push_back(std::move(part.capture));
    }
  }
  return 0;
}

int read_capture(const std::string& path, Capture* out) {
  std::vector<Part> parts;
  if (int rc = read_parts(path, &parts)) return rc;
  *out = std::move(parts.front().capture);
  return 0;
}

}  // namespace sixdof::cli
