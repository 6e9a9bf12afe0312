#include "live/play_loop.h"

#include <gtest/gtest.h>

#include <thread>

#include "net/raw_ws_client.h"
#include "performer/performance_script.h"
#include "support/play_character.h"

namespace kw {
namespace {

struct World {
  const Skeleton& sk = test::play_character().sk;
  std::shared_ptr<const ReferenceMotion> walk = test::play_character().walk;
  std::vector<PersonFrame> stand = render_performance(sk, "stand");
};

World& world() {
  static World w;
  return w;
}

// `frames` of the standing routine, every third tick without one; ends after the last
class FakeSource : public PoseSource {
 public:
  explicit FakeSource(size_t frames) : frames_(frames) {}
  const PersonFrame* next() override {
    const size_t k = handed_++;
    return k < frames_ && k % 3 != 2 ? &world().stand[k % world().stand.size()] : nullptr;
  }
  bool ended() const override { return handed_ >= frames_; }
  std::string name() const override { return "fake"; }
  size_t handed() const { return handed_; }

 private:
  size_t frames_;
  size_t handed_ = 0;
};

// rules that count their frames and pass them on
class FakeRules : public PlayRules {
 public:
  explicit FakeRules(long* ticks) : ticks_(ticks) {}
  void tick(PlaySession& session, const PersonFrame* input,
            const std::function<void()>& mid_frame) override {
    ++*ticks_;
    session.tick(input, mid_frame);
  }
  void fire(Side) override {}
  std::string name() const override { return "fake"; }
  std::vector<std::pair<std::string, double>> score() const override { return {{"hits", 0}}; }
  std::vector<StateObject> objects(const Simulation&) const override { return {}; }

 private:
  long* ticks_;
};

// plain worlds, "fake" with FakeRules; counts the worlds made and names the last
struct Worlds {
  long made = 0, rule_ticks = 0;
  std::string last;
  PlayLoop::WorldFactory factory() {
    return [this](const std::string& game) {
      ++made;
      last = game;
      auto w = make_play_world(world().sk, world().walk, ThetaSource());
      if (game == "fake") w->rules = std::make_unique<FakeRules>(&rule_ticks);
      return w;
    };
  }
};

PlayLoopOptions unpaced(long ticks = 0) {
  PlayLoopOptions o;
  o.pace.paced = false;
  o.ticks = ticks;
  return o;
}

TEST(PlayLoop, PlaysTheSourceUntilItEnds) {
  Worlds worlds;
  auto source = std::make_unique<FakeSource>(20);
  const FakeSource& fake = *source;
  PlayLoopOptions o = unpaced();
  o.record = true;
  PlayLoop loop(world().sk, worlds.factory(), "none", std::move(source), nullptr, o);
  loop.run();
  // the tick that finds the source ended is not played (a file's last frame, as ./kw play)
  EXPECT_EQ(fake.handed(), 20u);
  EXPECT_EQ(loop.stats().ticks, 19);
  EXPECT_EQ(loop.world().session->stats().frames, 19);
  // the frames that came, in order; the missing ones reused
  EXPECT_EQ(loop.recorded().size(), 13u);
  EXPECT_EQ(loop.world().session->stats().input_frames_reused, 6);
  EXPECT_EQ(worlds.made, 1);
  EXPECT_EQ(loop.stats().states, 0);  // no viewer
}

TEST(PlayLoop, StopsAfterItsTicksOrWhenAsked) {
  Worlds worlds;
  PlayLoop loop(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000), nullptr,
                unpaced(7));
  long after = 0;
  loop.after_tick = [&](long tick, double ms) {
    EXPECT_EQ(tick, after++);
    EXPECT_GE(ms, 0.0);
  };
  loop.run();
  EXPECT_EQ(loop.stats().ticks, 7);
  EXPECT_EQ(after, 7);
  PlayLoop asked(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000), nullptr,
                 unpaced());
  asked.run([&] { return asked.stats().ticks >= 4; });
  EXPECT_EQ(asked.stats().ticks, 4);
}

TEST(PlayLoop, TheRulesStepTheWorldAndSeeTheSessionFirst) {
  Worlds worlds;
  PlayLoop loop(world().sk, worlds.factory(), "fake", std::make_unique<FakeSource>(1000), nullptr,
                unpaced(5));
  long before = 0;
  loop.before_tick = [&](PlaySession& session) {
    EXPECT_EQ(&session, loop.world().session.get());
    EXPECT_EQ(session.stats().frames, before++);
  };
  loop.run();
  EXPECT_EQ(worlds.rule_ticks, 5);
  EXPECT_EQ(before, 5);
  EXPECT_EQ(loop.world().session->stats().frames, 5);
}

TEST(PlayLoop, PacedToTheClock) {
  Worlds worlds;
  PlayLoopOptions o;
  o.ticks = 6;
  PlayLoop loop(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000), nullptr,
                o);
  loop.run();
  EXPECT_EQ(loop.stats().ticks, 6);
  EXPECT_GE(loop.stats().wall_s, 6 * 0.0333);
}

TEST(PlayLoop, LiveInputNeedsAServer) {
  Worlds worlds;
  EXPECT_THROW(PlayLoop(world().sk, worlds.factory(), "none", nullptr, nullptr, unpaced()),
               std::invalid_argument);
}

// A server with a viewer connected that has sent `commands` (control messages), all received.
struct Viewer {
  std::unique_ptr<WebServer> server;
  RawWsClient client;

  explicit Viewer(const std::vector<std::string>& commands) {
    WebServerConfig config;
    config.bind = parse_bind_address("127.0.0.1:0");
    server = WebServer::start(config);
    EXPECT_TRUE(client.connect(server->port()));
    for (const std::string& c : commands) EXPECT_TRUE(client.send_text(c));
    for (int i = 0; i < 400 && server->counters().commands_received < commands.size(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(server->counters().commands_received, commands.size());
  }
};

std::string control(const std::string& command, const std::string& name = "") {
  return R"({"type":"control","version":1,"command":")" + command + "\"" +
         (name.empty() ? "" : R"(,"name":")" + name + "\"") + "}";
}

TEST(PlayLoop, StreamsTwoStatesAFrame) {
  Viewer v({});
  Worlds worlds;
  PlayLoop loop(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000),
                v.server.get(), unpaced(10));
  loop.run();
  EXPECT_EQ(loop.stats().states, 20);
  EXPECT_EQ(loop.source().name(), "fake");
}

TEST(PlayLoop, APausedLoopStreamsButPlaysNoFrame) {
  Viewer v({control("pause")});
  Worlds worlds;
  PlayLoop loop(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000),
                v.server.get(), unpaced(10));
  loop.run([&] { return loop.stats().states >= 3; });
  EXPECT_EQ(loop.stats().ticks, 0);
  EXPECT_EQ(loop.world().session->stats().frames, 0);
  EXPECT_EQ(loop.stats().states, 3);
}

TEST(PlayLoop, AGameChosenInTheViewerRebuildsTheWorld) {
  Viewer v({control("game", "fake")});
  Worlds worlds;
  PlayLoopOptions o = unpaced(4);
  o.games = {"none", "fake"};
  PlayLoop loop(world().sk, worlds.factory(), "none", std::make_unique<FakeSource>(1000),
                v.server.get(), o);
  loop.run();
  EXPECT_EQ(worlds.made, 2);
  EXPECT_EQ(worlds.last, "fake");
  ASSERT_NE(loop.world().rules, nullptr);
  EXPECT_EQ(worlds.rule_ticks, 4);  // every frame in the new world
  EXPECT_EQ(loop.world().session->stats().frames, 4);
}

// the loop after 3 frames, the viewer having chosen `recording` first
struct ChosenRecording {
  Viewer v;
  Worlds worlds;
  std::unique_ptr<PlayLoop> loop;
  explicit ChosenRecording(const std::string& recording) : v({control("recording", recording)}) {
    PlayLoopOptions o = unpaced(3);
    o.recordings = {{"wave", "routine:wave"}};
    loop = std::make_unique<PlayLoop>(world().sk, worlds.factory(), "none",
                                      std::make_unique<FakeSource>(1000), v.server.get(), o);
    loop->run();
  }
};

TEST(PlayLoop, ARecordingChosenInTheViewerReplacesTheSource) {
  const ChosenRecording r("wave");
  EXPECT_EQ(r.loop->source().name(), "routine:wave");
  EXPECT_FALSE(r.loop->live());
  EXPECT_EQ(r.worlds.made, 1);
  EXPECT_EQ(r.loop->world().session->stats().frames, 3);
}

TEST(PlayLoop, LiveInputFromTheWebSocket) {
  const ChosenRecording r("live");
  EXPECT_TRUE(r.loop->live());
  EXPECT_EQ(r.loop->source().name(), "ws");
  // no pose came: every frame reuses the last
  EXPECT_EQ(r.loop->world().session->stats().input_frames_reused, 3);
}

}  // namespace
}  // namespace kw
