// End to end: a real server on a free loopback port, talked to through the raw-socket client.
#include "net/web_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "core/error.h"
#include "net/pose_json.h"
#include "net/web_root.h"
#include "net/ws_test_client.h"

namespace kw {
namespace {

using nlohmann::json;
using test::WsTestClient;

// waits up to timeout_s for `done`, polling
bool wait_until(const std::function<bool()>& done, double timeout_s = 3.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

// a text message of the given "type" (and error "code", if given)
std::function<bool(const std::string&)> is_message(const std::string& type,
                                                   const std::string& code = "") {
  return [=](const std::string& text) {
    const json message = json::parse(text, nullptr, false);
    if (!message.is_object() || message.value("type", "") != type) return false;
    return code.empty() || message.value("code", "") == code;
  };
}

class WebServerTest : public ::testing::Test {
 protected:
  void start(WebServerConfig config = default_web_server_config()) {
    config.bind.port = 0;
    if (config.web_root.empty()) config.web_root = web_.root();
    server_ = WebServer::start(config);
    ASSERT_GT(server_->port(), 0);
  }
  // a connected client that has read the server's hello
  std::unique_ptr<WsTestClient> connect() {
    auto client = std::make_unique<WsTestClient>();
    EXPECT_TRUE(client->connect(server_->port())) << client->handshake_status();
    EXPECT_TRUE(client->receive_text_where(is_message("hello"), 2.0).has_value());
    return client;
  }
  // the next pose the loop would take, waiting for it
  std::optional<ReceivedPose> next_pose(double timeout_s = 2.0) {
    ReceivedPose pose;
    if (wait_until([&] { return server_->take_pose(&pose); }, timeout_s)) return pose;
    return std::nullopt;
  }

  test::TempWebRoot web_;
  std::unique_ptr<WebServer> server_;
};

TEST_F(WebServerTest, PoseFromARealClientArrivesAsTheRightFrame) {
  start();
  auto client = connect();
  ASSERT_TRUE(client->send_text(test::kinect_pose_json(4.25).dump()));
  const auto pose = next_pose();
  ASSERT_TRUE(pose.has_value());
  EXPECT_DOUBLE_EQ(pose->frame.time_s, 4.25);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_TRUE(pose->frame.positions[j].isApprox(test::test_joint_position(j))) << j;
  }
  EXPECT_EQ(pose->frame.state(Joint::kHead), TrackingState::kInferred);
  EXPECT_EQ(pose->frame.hand_left, HandState::kClosed);
  EXPECT_EQ(pose->sequence, 1u);
  EXPECT_GT(pose->client_id, 0);
  EXPECT_EQ(server_->counters().poses_received, 1u);
  // the BlazePose variant on the same connection
  ASSERT_TRUE(client->send_text(test::blazepose_json(5.0).dump()));
  const auto webcam = next_pose();
  ASSERT_TRUE(webcam.has_value());
  EXPECT_DOUBLE_EQ(webcam->frame.time_s, 5.0);
  EXPECT_EQ(webcam->sequence, 2u);
}

TEST_F(WebServerTest, ControlCommandReachesTheLoop) {
  start();
  auto client = connect();
  client->send_text(R"({"type":"control","version":1,"command":"push","direction_deg":90,)"
                    R"("force_n":200})");
  ControlCommand command;
  ASSERT_TRUE(wait_until([&] { return server_->pop_command(&command); }));
  EXPECT_EQ(command.kind, ControlKind::kPush);
  EXPECT_DOUBLE_EQ(command.push_force_n, 200.0);
}

TEST_F(WebServerTest, MalformedMessageGetsAnErrorAndTheConnectionKeepsWorking) {
  start();
  auto client = connect();
  client->send_text("{\"type\":\"pose\", oops");
  const auto error = client->receive_text_where(is_message("error", "bad_message"), 2.0);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(json::parse(*error)["message"].get<std::string>().find("not valid JSON"),
            std::string::npos);
  json short_joints = test::kinect_pose_json();
  short_joints["joints"].erase(0);
  client->send_text(short_joints.dump());
  const auto field_error = client->receive_text_where(is_message("error", "bad_message"), 2.0);
  ASSERT_TRUE(field_error.has_value());
  EXPECT_NE(field_error->find("joints: expected 25 elements, got 24"), std::string::npos);
  // binary and fragmented frames: an error each, and still connected
  client->send_frame(2, "\x01\x02\x03");
  EXPECT_TRUE(client->receive_text_where(is_message("error", "not_text"), 2.0).has_value());
  client->send_frame(1, "{\"type\":", false);
  client->send_frame(0, "\"pose\"}", true);
  EXPECT_TRUE(client->receive_text_where(is_message("error", "not_text"), 2.0).has_value());
  // the stream continues
  client->send_text(test::kinect_pose_json(7.0).dump());
  const auto pose = next_pose();
  ASSERT_TRUE(pose.has_value());
  EXPECT_DOUBLE_EQ(pose->frame.time_s, 7.0);
  const NetCounters counters = server_->counters();
  EXPECT_EQ(counters.messages_rejected, 2u);
  EXPECT_EQ(counters.not_text, 3u);  // binary, fragment start, continuation
  EXPECT_EQ(counters.poses_received, 1u);
}

TEST_F(WebServerTest, OversizedMessageIsRefusedAndTheConnectionClosed) {
  start();
  auto client = connect();
  const std::string huge(200 * 1024, ' ');
  client->send_text(huge);
  EXPECT_TRUE(client->receive_text_where(is_message("error", "too_large"), 3.0).has_value());
  // then a close frame (1009) or the end of the connection
  bool closed = false;
  for (int i = 0; i < 10 && !closed; ++i) {
    const auto message = client->receive(0.5);
    closed = client->closed_by_server() || (message && message->opcode == 8);
  }
  EXPECT_TRUE(closed);
  EXPECT_EQ(server_->counters().too_large, 1u);
  EXPECT_EQ(server_->counters().poses_received, 0u);
  // the server serves others
  auto other = connect();
  other->send_text(test::kinect_pose_json().dump());
  EXPECT_TRUE(next_pose().has_value());
}

TEST_F(WebServerTest, FloodIsRateLimitedAndTheServerStaysUp) {
  WebServerConfig config;
  config.limits.max_messages_per_s = 120;
  config.limits.message_burst = 60;
  start(config);
  auto client = connect();
  const std::string pose = test::kinect_pose_json().dump();
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(client->send_text(pose));
  EXPECT_TRUE(client->receive_text_where(is_message("error", "rate_limited"), 3.0).has_value());
  ASSERT_TRUE(wait_until([&] {
    const NetCounters c = server_->counters();
    return c.poses_received + c.rate_limited == 3000;
  }));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const NetCounters counters = server_->counters();
  EXPECT_GT(counters.rate_limited, 0u);
  EXPECT_LE(counters.poses_received, 60 + 120 * elapsed + 2);
  // still up: the flooder's connection, a new client and plain HTTP all work
  EXPECT_EQ(test::http_request(server_->port(), "/app.js").status, 200);
  auto other = connect();
  ReceivedPose drained;
  while (server_->take_pose(&drained)) {
  }
  other->send_text(test::kinect_pose_json(9.0).dump());
  const auto pose_after = next_pose();
  ASSERT_TRUE(pose_after.has_value());
  EXPECT_DOUBLE_EQ(pose_after->frame.time_s, 9.0);
}

TEST_F(WebServerTest, ClientVanishingMidMessageDoesNotHurt) {
  start();
  {
    auto client = connect();
    client->send_frame_header(1, 1000);  // announces 1000 bytes
    client->send_raw(std::string(10, 'x'));
    client->drop();
  }
  {
    // half a frame header
    auto client = connect();
    client->send_raw("\x81");
    client->drop();
  }
  {
    // mid-handshake
    WsTestClient half;
    ASSERT_TRUE(half.open(server_->port()));
    half.send_raw("GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: webs");
    half.drop();
  }
  EXPECT_TRUE(wait_until([&] { return server_->counters().clients_connected == 0; }));
  auto other = connect();
  other->send_text(test::kinect_pose_json(3.0).dump());
  const auto pose = next_pose();
  ASSERT_TRUE(pose.has_value());
  EXPECT_DOUBLE_EQ(pose->frame.time_s, 3.0);
  EXPECT_EQ(server_->counters().poses_received, 1u);
}

TEST_F(WebServerTest, SeveralClientsAtOnce) {
  WebServerConfig config;
  config.limits.max_clients = 4;
  start(config);
  std::vector<std::unique_ptr<WsTestClient>> clients;
  for (int i = 0; i < 4; ++i) clients.push_back(connect());
  EXPECT_TRUE(wait_until([&] { return server_->counters().clients_connected == 4; }));
  // one more is refused before the handshake
  WsTestClient fifth;
  EXPECT_FALSE(fifth.connect(server_->port()));
  EXPECT_EQ(fifth.handshake_status(), 503);
  // all four send at once
  std::vector<std::thread> senders;
  for (int i = 0; i < 4; ++i) {
    senders.emplace_back([&, i] {
      for (int k = 0; k < 20; ++k)
        clients[i]->send_text(test::kinect_pose_json(i * 100 + k).dump());
    });
  }
  for (auto& t : senders) t.join();
  EXPECT_TRUE(wait_until([&] { return server_->counters().poses_received == 80; }));
  // a state reaches every client
  EXPECT_EQ(server_->broadcast(R"({"type":"state","version":1,"time":1})"), 4);
  for (auto& client : clients) {
    EXPECT_TRUE(client->receive_text_where(is_message("state"), 2.0).has_value());
  }
  EXPECT_TRUE(wait_until([&] { return server_->counters().states_sent == 4; }));
}

TEST_F(WebServerTest, BroadcastNeverBlocksOnASlowClient) {
  start();
  auto reader = connect();
  auto sleeper = connect();  // never reads
  ASSERT_TRUE(wait_until([&] { return server_->counters().clients_connected == 2; }));
  const std::string state(60 * 1024, 'x');
  double worst_s = 0.0;
  int offered = 0;
  for (int i = 0; i < 300; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    offered += server_->broadcast(state);
    worst_s = std::max(
        worst_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  // a blocking broadcast would wait seconds on the sleeper's full socket; allow for a loaded
  // machine
  EXPECT_LT(worst_s, 0.1);
  EXPECT_GT(server_->counters().states_dropped, 0u);
  // the reading client still gets states
  const auto got = reader->receive(2.0);
  EXPECT_TRUE(got.has_value()) << "sent " << server_->counters().states_sent << " dropped "
                               << server_->counters().states_dropped << " closed "
                               << reader->closed_by_server() << " offered " << offered
                               << " connected " << server_->counters().clients_connected;
}

TEST_F(WebServerTest, StaticFileIsServed) {
  start();
  const auto app = test::http_request(server_->port(), "/app.js");
  EXPECT_EQ(app.status, 200);
  EXPECT_EQ(app.body, "console.log('hi');");
  EXPECT_NE(app.head.find("javascript"), std::string::npos) << app.head;
  const auto index = test::http_request(server_->port(), "/");
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.body, "<html>kinectwalker</html>");
  EXPECT_EQ(test::http_request(server_->port(), "/app.js", "HEAD").status, 200);
  EXPECT_EQ(test::http_request(server_->port(), "/missing.js").status, 404);
  EXPECT_EQ(test::http_request(server_->port(), "/empty/").status, 404);  // no listing
  EXPECT_EQ(test::http_request(server_->port(), "/app.js", "PUT").status, 405);
  EXPECT_EQ(test::http_request(server_->port(), "/app.js", "DELETE").status, 405);
}

TEST_F(WebServerTest, PathTraversalIsRefused) {
  start();
  const char* attacks[] = {
      "/../outside/secret.txt",
      "/sub/../../outside/secret.txt",
      "/%2e%2e/outside/secret.txt",
      "/%2E%2E/outside/secret.txt",
      "/%2e%2e%2foutside%2fsecret.txt",
      "/sub/%2e%2e/%2e%2e/outside/secret.txt",
      "/..%2f..%2foutside/secret.txt",
      "/%252e%252e/outside/secret.txt",
      "/..\\outside\\secret.txt",
      "/%5c..%5coutside%5csecret.txt",
      "/out/secret.txt",  // symlink out of the root
      "/passwd",          // symlink to a file out of the root
      "/.secret",
      "//../outside/secret.txt",
      "/./../outside/secret.txt",
  };
  for (const char* target : attacks) {
    const auto response = test::http_request(server_->port(), target);
    EXPECT_TRUE(response.status == 403 || response.status == 404 || response.status == 400)
        << target << " gave " << response.status;
    EXPECT_EQ(response.body.find("TOP SECRET"), std::string::npos) << target;
    EXPECT_EQ(response.body.find("hidden"), std::string::npos) << target;
  }
}

TEST_F(WebServerTest, ForeignOriginAndHostAreRefused) {
  start();
  WsTestClient cross_site;
  EXPECT_FALSE(cross_site.connect(server_->port(), "/ws", "Origin: http://evil.example\r\n"));
  WsTestClient same_site;
  EXPECT_TRUE(
      same_site.connect(server_->port(), "/ws",
                        "Origin: http://127.0.0.1:" + std::to_string(server_->port()) + "\r\n"));
  // a rebound DNS name reaching loopback
  const auto rebound =
      test::http_request(server_->port(), "/app.js", "GET", "Host: evil.example\r\n");
  EXPECT_NE(rebound.status, 200);
  EXPECT_GE(server_->counters().clients_refused, 1u);
}

// a non-loopback IPv4 address of this machine, or "" if it has none
std::string non_loopback_address() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string found;
  for (ifaddrs* a = list; a && found.empty(); a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if ((ntohl(in->sin_addr.s_addr) >> 24) == 127) continue;
    char text[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &in->sin_addr, text, sizeof text);
    found = text;
  }
  freeifaddrs(list);
  return found;
}

TEST_F(WebServerTest, BindsLoopbackByDefault) {
  EXPECT_EQ(default_web_server_config().bind.host, "127.0.0.1");
  testing::internal::CaptureStderr();
  start();
  EXPECT_EQ(testing::internal::GetCapturedStderr().find("WARNING"), std::string::npos);
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/");
  const std::string other = non_loopback_address();
  if (other.empty()) GTEST_SKIP() << "this machine has no non-loopback IPv4 address";
  // the port is not reachable on the machine's other address
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(server_->port()));
  inet_pton(AF_INET, other.c_str(), &address.sin_addr);
  EXPECT_NE(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << other;
  close(fd);
}

TEST(WebServer, NonLoopbackBindIsAnnounced) {
  WebServerConfig config;
  config.bind = parse_bind_address("0.0.0.0:0");
  testing::internal::CaptureStderr();
  auto server = WebServer::start(config);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("WARNING"), std::string::npos);
  EXPECT_NE(said.find("NOT loopback"), std::string::npos);
}

TEST(WebServer, StartErrorsAreClear) {
  WebServerConfig config;
  config.bind.port = 0;
  config.web_root = "/nonexistent/kw_web_root";
  EXPECT_THROW(WebServer::start(config), InputError);
  // a port in use
  config.web_root.clear();
  auto first = WebServer::start(config);
  config.bind.port = first->port();
  try {
    WebServer::start(config);
    FAIL() << "a second server on the same port started";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first->port())), std::string::npos);
  }
}

TEST_F(WebServerTest, StopsPromptlyWithClientsConnected) {
  start();
  auto a = connect();
  auto b = connect();
  b->send_frame_header(1, 500);  // and one stuck mid-message
  const auto t0 = std::chrono::steady_clock::now();
  server_.reset();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

}  // namespace
}  // namespace kw
