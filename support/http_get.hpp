#pragma once
// One HTTP(S) GET with libcurl for the live data sources (weather, traffic counts): bounded in
// time and size, web addresses only (also after redirects), certificates checked.
#include <cstddef>
#include <string>

namespace polis {

struct HttpGetOptions {
  long connect_timeout_ms = 3000;
  long total_timeout_ms = 5000;
  std::size_t max_bytes = 1 << 20;
};

struct HttpResult {
  bool ok = false;
  std::string body;
  std::string error;       // why not ok: timed out, HTTP status, too large, ...
  bool oversized = false;  // the answer passed max_bytes: cut off there
};

HttpResult httpGet(const std::string& url, const HttpGetOptions& options);

}  // namespace polis
