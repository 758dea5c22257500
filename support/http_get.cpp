#include "support/http_get.hpp"

#include <curl/curl.h>

#include <mutex>

namespace polis {
namespace {

struct Transfer {
  HttpResult* result;
  std::size_t max_bytes;
};

size_t appendBody(char* data, size_t size, size_t count, void* user) {
  auto* transfer = static_cast<Transfer*>(user);
  HttpResult* result = transfer->result;
  if (result->body.size() + size * count > transfer->max_bytes) {
    result->oversized = true;
    return 0;  // aborts the transfer
  }
  result->body.append(data, size * count);
  return size * count;
}

}  // namespace

HttpResult httpGet(const std::string& url, const HttpGetOptions& options) {
  static std::once_flag init;
  std::call_once(init, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  HttpResult result;
  CURL* curl = curl_easy_init();
  if (!curl) {
    result.error = "libcurl could not start";
    return result;
  }
  char message[CURL_ERROR_SIZE]{};
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, appendBody);
  Transfer transfer{&result, options.max_bytes};
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &transfer);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, message);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, options.connect_timeout_ms);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, options.total_timeout_ms);
  // Timeouts by signal would break worker threads; libcurl then needs the threaded resolver.
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(curl, CURLOPT_MAXREDIRS, 3L);
  // Web addresses only, also after a redirect (no file:, no other protocol a URL could name),
  // and the server's certificate checked: libcurl's defaults, stated so no change drops them.
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYPEER, 1L);
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYHOST, 2L);
  curl_easy_setopt(curl, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(options.max_bytes));
  curl_easy_setopt(curl, CURLOPT_USERAGENT, "polis/0.1 (city renderer)");
  const CURLcode code = curl_easy_perform(curl);
  long status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
  curl_easy_cleanup(curl);
  if (result.oversized || code == CURLE_FILESIZE_EXCEEDED) {
    result.error = "answer larger than " + std::to_string(options.max_bytes >> 10) + " KiB, cut off";
    return result;
  }
  if (code != CURLE_OK) {
    result.error = *message ? message : curl_easy_strerror(code);
    if (code == CURLE_OPERATION_TIMEDOUT) result.error = "timed out: " + result.error;
    return result;
  }
  if (status < 200 || status >= 300) {
    result.error = "HTTP status " + std::to_string(status);
    return result;
  }
  result.ok = true;
  return result;
}


}  // namespace polis
