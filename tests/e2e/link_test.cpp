// `uavca sitl` and `uavca link` as two processes on loopback UDP: a head-on encounter that
// crashes when nobody listens is flown apart by the link's uploads. Also the link's answer to
// junk on its port, and their bad input.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <random>

#include "cli.hpp"

namespace uavca::e2e {
namespace {

constexpr const char* kHeadOn = R"({"uavs": [
  {"id": "a", "start": [100, 250], "waypoints": [[400, 250]]},
  {"id": "b", "start": [400, 250], "waypoints": [[100, 250]]}]})";

// A port of this process's own, so parallel test processes do not meet.
int test_port(int offset) { return 20000 + (::getpid() * 7 + offset) % 20000; }

class LinkTest : public CliTest {
 protected:
  // Runs the link in the background and the vehicles in the foreground; both outputs parsed.
  void fly(const std::string& planner, int port, nlohmann::json& sitl, nlohmann::json& link) {
    const std::string scenario = write("head-on.json", kHeadOn);
    const std::string endpoint = "udp:127.0.0.1:" + std::to_string(port);
    const std::string u = quoted(UAVCA_BINARY);
    const std::string script =
        u + " link --listen " + endpoint + " --planner " + planner +
        " --origin 32.6,-85.49 --field 500 --speedup 5 --idle-exit 3 --duration 120 >" +
        quoted(path("link.json")) + " 2>" + quoted(path("link.err")) + " & L=$!; sleep 0.5; " + u +
        " sitl --vehicles " + quoted(scenario) + " --connect " + endpoint +
        " --origin 32.6,-85.49 --speedup 5 --wait 2 >" + quoted(path("sitl.json")) + " 2>" +
        quoted(path("sitl.err")) + "; S=$?; wait $L; exit $((S | $?))";
    const int raw = std::system(("bash -c " + quoted(script)).c_str());
    ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0)
        << read_all(path("link.err")) << read_all(path("sitl.err"));
    sitl = nlohmann::json::parse(read_all(path("sitl.json")));
    link = nlohmann::json::parse(read_all(path("link.json")));
  }
};

TEST_F(LinkTest, HeadOnCrashesWithNobodyListening) {
  write("head-on.json", kHeadOn);
  const auto r = run("sitl --vehicles " + quoted(path("head-on.json")) +
                     " --connect udp:127.0.0.1:" + std::to_string(test_port(1)) +
                     " --origin 32.6,-85.49 --speedup 20");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["crashes"], 1);
}

TEST_F(LinkTest, LinkUploadsAnAvoidanceMissionAndTheVehiclesFlyIt) {
  nlohmann::json sitl, link;
  fly("cooperative", test_port(2), sitl, link);
  EXPECT_EQ(link["vehicles"], 2);
  EXPECT_GT(link["avoidance_uploads"].get<int>(), 0);
  EXPECT_EQ(link["restores"], 2);
  EXPECT_EQ(link["uploads_failed"], 0);
  EXPECT_GT(sitl["missions_received"].get<int>(), 0);
  EXPECT_EQ(sitl["crashes"], 0) << sitl.dump(2);
  EXPECT_EQ(sitl["completed"], 2);
  EXPECT_GT(sitl["min_separation_m"].get<double>(), 4.11);
  EXPECT_EQ(link["frames"]["bad_checksum"], 0);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Random datagrams at the link's port: counted and dropped, and the link still exits cleanly.
TEST_F(LinkTest, JunkOnThePortIsCountedAndDropped) {
  const int port = test_port(3);
  const std::string cmd =
      quoted(UAVCA_BINARY) + " link --listen udp:127.0.0.1:" + std::to_string(port) +
      " --duration 2 >" + quoted(path("out.json")) + " 2>" + quoted(path("err.txt")) + " &";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  // Sent once the link says it listens, and read once it has written its summary: however slow
  // the machine (valgrind, a loaded CI), not after fixed delays.
  ASSERT_TRUE(eventually([&] { return contains(read_all(path("err.txt")), "listening on"); }))
      << read_all(path("err.txt"));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(std::uint16_t(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::uint8_t> junk(1 + rng() % 280);
    for (auto& b : junk) b = std::uint8_t(rng());
    if (i % 3 == 0) junk[0] = 0xFD;  // looks like the start of a frame
    (void)::sendto(fd, junk.data(), junk.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  }
  ::close(fd);
  ASSERT_TRUE(eventually([&] { return contains(read_all(path("out.json")), "}"); }))
      << read_all(path("err.txt"));
  const auto out = nlohmann::json::parse(read_all(path("out.json")));
  const auto& frames = out["frames"];
  EXPECT_GT(frames["junk_bytes"].get<int>() + frames["bad_checksum"].get<int>() +
                frames["truncated"].get<int>() + frames["unknown_message"].get<int>(),
            100);
  EXPECT_EQ(out["vehicles"], 0);
}

TEST_F(LinkTest, BadEndpointsAndOptionsExitTwo) {
  for (const std::string args :
       {"link --listen tcp:127.0.0.1:14550", "link --listen udp:127.0.0.1:99999",
        "link --listen udp:127.0.0.1:14550 --speedup 0",
        "link --listen udp:127.0.0.1:14550 --planner nope",
        "sitl --vehicles missing.json --connect udp:127.0.0.1:14550 --origin 1,2",
        "sitl --vehicles x.json --connect udp:127.0.0.1"}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("uavca"), std::string::npos) << args;
  }
  write("s.json", kHeadOn);
  const auto r =
      run("sitl --vehicles " + quoted(path("s.json")) + " --connect udp:127.0.0.1:14550");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--origin"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace uavca::e2e
