// Static files for the viewer, served from one web root only (issue 6, issue 8 "Limits and
// exposure"): no path outside the root (plain or percent-encoded "..", symlinks leading out), no
// hidden files, no directory listings; a folder gives its index.html or 404.
#pragma once

#include <string>
#include <string_view>

struct mg_connection;

namespace kw {

struct StaticLookup {
  int status = 404;  // 200: serve `path`; otherwise the HTTP status to answer with
  std::string path;  // the file's real absolute path when status is 200
};

// Where the request path `decoded_path` (already percent-decoded once, as civetweb gives it; no
// query) leads under `web_root` (a real absolute path, see real_web_root). 403 for a ".." or "."
// segment, a backslash or a path resolving outside the root; 404 for a missing, hidden, special
// or folder-without-index path.
StaticLookup resolve_static_path(const std::string& web_root, std::string_view decoded_path);

// The web root's real absolute path (symlinks resolved); throws InputError if it is not a folder.
std::string real_web_root(const std::string& web_root);

// Answers a GET or HEAD request on `conn` with the file `lookup` names (or its error status);
// other methods get 405. Returns the HTTP status sent.
int send_static_file(mg_connection* conn, const StaticLookup& lookup, bool head_only);

}  // namespace kw
