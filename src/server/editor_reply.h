// What the editor's HTTP API answers (docs/cli.md, `serve`): a status, a body and, for a download,
// the file name it is saved under. Independent of the HTTP library, so the API is testable directly.
#pragma once
#include <string>

namespace rq::server {

/// One answer of the API.
struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string download_name;   // not empty: the browser saves the body under this name
};

/// A JSON reply {"ok": false, "kind": kind, "error": message} with the given status.
Reply error_reply(int status, const std::string& kind, const std::string& message);

}  // namespace rq::server
