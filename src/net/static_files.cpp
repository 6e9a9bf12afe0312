#include "net/static_files.h"

#include <civetweb.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace kw {

namespace {

// realpath(3) as a string; empty if the path does not exist
std::string real_path(const std::string& path) {
  char buffer[PATH_MAX];
  if (realpath(path.c_str(), buffer) == nullptr) return {};
  return buffer;
}

bool is_inside(const std::string& root, const std::string& path) {
  return path == root || (path.size() > root.size() && path.compare(0, root.size(), root) == 0 &&
                          path[root.size()] == '/');
}

bool is_regular_file(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool is_directory(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

}  // namespace

std::string real_web_root(const std::string& web_root) {
  const std::string root = real_path(web_root);
  if (root.empty() || !is_directory(root)) {
    throw InputError(web_root, 0, "web root is not a folder");
  }
  return root;
}

StaticLookup resolve_static_path(const std::string& web_root, std::string_view decoded_path) {
  if (decoded_path.empty() || decoded_path.front() != '/') return {400, {}};
  // walk the segments: refuse dot segments and backslashes, hide dotfiles
  size_t start = 1;
  while (start <= decoded_path.size()) {
    size_t end = decoded_path.find('/', start);
    if (end == std::string_view::npos) end = decoded_path.size();
    const std::string_view segment = decoded_path.substr(start, end - start);
    if (segment == "." || segment == "..") return {403, {}};
    if (segment.find('\\') != std::string_view::npos) return {403, {}};
    if (segment.find('\0') != std::string_view::npos) return {400, {}};
    if (!segment.empty() && segment.front() == '.') return {404, {}};
    start = end + 1;
  }
  std::string resolved = real_path(web_root + std::string(decoded_path));
  if (resolved.empty()) return {404, {}};
  // a symlink inside the root may lead out of it
  if (!is_inside(web_root, resolved)) return {403, {}};
  if (is_directory(resolved)) {
    resolved = real_path(resolved + "/index.html");
    if (resolved.empty()) return {404, {}};
    if (!is_inside(web_root, resolved)) return {403, {}};
  }
  if (!is_regular_file(resolved)) return {404, {}};
  return {200, resolved};
}

int send_static_file(mg_connection* conn, const StaticLookup& lookup, bool head_only) {
  if (lookup.status != 200) {
    const char* text = lookup.status == 403   ? "Forbidden"
                       : lookup.status == 400 ? "Bad request"
                       : lookup.status == 405 ? "Method not allowed"
                                              : "Not found";
    mg_send_http_error(conn, lookup.status, "%s", text);
    return lookup.status;
  }
  // O_NOFOLLOW: the path was resolved; a symlink swapped in since is refused
  const int fd = open(lookup.path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  struct stat info {};
  if (fd < 0 || fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    if (fd >= 0) close(fd);
    mg_send_http_error(conn, 404, "%s", "Not found");
    return 404;
  }
  // cross-origin isolated (every file is served from here): the webcam page's TF.js then runs
  // its WebAssembly on several threads (SharedArrayBuffer), docs/live.md
  mg_printf(conn,
            "HTTP/1.1 200 OK\r\nContent-Type: %s\r\nContent-Length: %lld\r\n"
            "X-Content-Type-Options: nosniff\r\nCache-Control: no-cache\r\n"
            "Cross-Origin-Opener-Policy: same-origin\r\n"
            "Cross-Origin-Embedder-Policy: require-corp\r\n"
            "Connection: close\r\n\r\n",
            mg_get_builtin_mime_type(lookup.path.c_str()), static_cast<long long>(info.st_size));
  if (!head_only) {
    char buffer[16384];
    ssize_t n = 0;
    while ((n = read(fd, buffer, sizeof buffer)) > 0) {
      if (mg_write(conn, buffer, static_cast<size_t>(n)) <= 0) break;  // the client went away
    }
  }
  close(fd);
  return 200;
}

}  // namespace kw
