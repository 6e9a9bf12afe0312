// The server tests' client: the raw-socket one of src/net/raw_ws_client.h (the soak uses it too).
#pragma once

#include "net/raw_ws_client.h"

namespace kw::test {

using WsTestClient = RawWsClient;
using kw::http_request;
using kw::HttpResponse;

}  // namespace kw::test
