// The editor's API on a socket (cpp-httplib): binds, announces the URL and serves until killed.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "editor_api.h"

namespace rq::server {

/// Where to listen and what to accept.
struct HttpOptions {
  std::string host = "127.0.0.1";   // loopback unless --host says otherwise
  int port = 8765;                  // 0: any free port
  std::size_t max_body_bytes = 1 << 20;
};

/// Binds `options.host:port`, calls `on_listening` with the URL to open, then answers every
/// request with api.handle on a pool of threads until the process ends. Throws InputError when
/// the address cannot be bound (in use, or not an address of this machine).
void serve_http(EditorApi& api, const HttpOptions& options, const std::function<void(const std::string&)>& on_listening);

}  // namespace rq::server
