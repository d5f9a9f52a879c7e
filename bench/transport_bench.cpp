// One-way latency of a features message through Cyclone DDS on loopback, against its floor:
// a raw UDP datagram of the same size over loopback, the kernel path DDS rides on. Both are
// half a round trip to an echo (UDP: another thread; DDS: another process, this binary run
// with --mdock_features_echo, answering from its receive thread as the mother takes
// features; in one process Cyclone would deliver without the network), so no clocks are
// compared. Counters: median and p99 of the one-way time. Target: features p99 <= 1 ms.
//
//   build/bench/mdock_bench --benchmark_filter=Echo
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"
#include "mdock/util/quantile.hpp"
#include "mdock_msgs/msg/ImageFeatures.h"

extern char** environ;

namespace mdock::bench {
namespace {

void ReportOneWay(benchmark::State& state, const std::vector<double>& round_trip_us) {
  std::vector<double> one_way(round_trip_us.size());
  std::transform(round_trip_us.begin(), round_trip_us.end(), one_way.begin(),
                 [](double x) { return x / 2.0; });
  state.counters["one_way_us_median"] = util::Quantile(one_way, 0.5);
  state.counters["one_way_us_p99"] = util::Quantile(one_way, 0.99);
}

double Micros(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// The features message's size on the wire, roughly: header, seq, five fields, a state.
constexpr std::size_t kDatagramBytes = 72;

void BM_UdpEchoLatency(benchmark::State& state) {
  const int a = ::socket(AF_INET, SOCK_DGRAM, 0), b = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  ::bind(a, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  ::bind(b, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  sockaddr_in addr_a{}, addr_b{};
  ::getsockname(a, reinterpret_cast<sockaddr*>(&addr_a), &len);
  len = sizeof addr;
  ::getsockname(b, reinterpret_cast<sockaddr*>(&addr_b), &len);
  std::thread echo([&] {
    char buf[kDatagramBytes];
    for (;;) {
      const ssize_t n = ::recv(b, buf, sizeof buf, 0);
      if (n <= 1) return;  // a 1-byte datagram ends the echo
      ::sendto(b, buf, static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&addr_a),
               sizeof addr_a);
    }
  });
  char buf[kDatagramBytes] = {1};
  std::vector<double> rtt;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    ::sendto(a, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&addr_b), sizeof addr_b);
    ::recv(a, buf, sizeof buf, 0);
    rtt.push_back(Micros(t0, std::chrono::steady_clock::now()));
  }
  ::sendto(a, buf, 1, 0, reinterpret_cast<sockaddr*>(&addr_b), sizeof addr_b);
  echo.join();
  ::close(a);
  ::close(b);
  ReportOneWay(state, rtt);
}
BENCHMARK(BM_UdpEchoLatency)->Unit(benchmark::kMicrosecond)->Iterations(3000);

// The echo side: writes back every features message it takes, from DDS's receive thread.
struct Echo {
  const transport::Writer<transport::wire::ImageFeatures>* back = nullptr;
  static void OnData(const transport::Reader<transport::wire::ImageFeatures>& reader,
                     void* context) {
    auto* echo = static_cast<Echo*>(context);
    mdock_msgs_msg_dds__ImageFeatures_ m{};
    while (reader.Take(&m)) echo->back->Write(m);
    dds_sample_free(&m, &mdock_msgs_msg_dds__ImageFeatures__desc, DDS_FREE_CONTENTS);
  }
};

constexpr dds_domainid_t kBenchDomain = 79;  // away from a ROS 2 system nearby
const auto kQos = transport::QosProfile::kReliable10;

void BM_FeaturesEchoLatency(benchmark::State& state) {
  // The echo process first, before this one starts DDS's threads.
  int to_echo[2];
  if (::pipe(to_echo) != 0) {
    state.SkipWithError("pipe failed");
    return;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_echo[0], 0);
  posix_spawn_file_actions_addclose(&actions, to_echo[1]);
  char self[] = "/proc/self/exe";
  char flag[] = "--mdock_features_echo";
  char* argv[] = {self, flag, nullptr};
  transport::UseLoopbackUnlessConfigured();
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, self, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(to_echo[0]);
  if (spawned != 0) {
    ::close(to_echo[1]);
    state.SkipWithError("cannot start the echo process");
    return;
  }
  std::vector<double> rtt;
  {
    const transport::Participant child(kBenchDomain);
    const transport::Writer<transport::wire::ImageFeatures> out(child, "bench/features", kQos);
    const transport::Reader<transport::wire::ImageFeatures> back_in(child, "bench/echo", kQos);
    for (int i = 0; i < 1000 && (out.MatchedReaders() == 0 || back_in.MatchedWriters() == 0); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (out.MatchedReaders() == 0 || back_in.MatchedWriters() == 0) {
      state.SkipWithError("the echo process was not discovered in 10 s");
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // its writer matched us too
      control::FeatureMessage message;
      message.features = {true, 319.5, 150.25, -0.0125, 287.0};
      mdock_msgs_msg_dds__ImageFeatures_ got{};
      for (auto _ : state) {
        ++message.seq;
        const mdock_msgs_msg_dds__ImageFeatures_ wire = transport::WireFromFeatureMessage(message);
        const auto t0 = std::chrono::steady_clock::now();
        out.Write(wire);
        while (!back_in.Take(&got)) back_in.Wait(DDS_SECS(1));
        rtt.push_back(Micros(t0, std::chrono::steady_clock::now()));
      }
      dds_sample_free(&got, &mdock_msgs_msg_dds__ImageFeatures__desc, DDS_FREE_CONTENTS);
    }
  }
  ::close(to_echo[1]);  // the echo's stdin ends: it exits
  int status = 0;
  ::waitpid(pid, &status, 0);
  ReportOneWay(state, rtt);
}
BENCHMARK(BM_FeaturesEchoLatency)->Unit(benchmark::kMicrosecond)->Iterations(3000);

}  // namespace

int RunFeaturesEcho() {
  transport::UseLoopbackUnlessConfigured();
  const transport::Participant mother(kBenchDomain);
  transport::Reader<transport::wire::ImageFeatures> in(mother, "bench/features", kQos);
  const transport::Writer<transport::wire::ImageFeatures> back(mother, "bench/echo", kQos);
  Echo echo{&back};
  in.SetDataAvailable(&Echo::OnData, &echo);
  // Until the benchmark closes our stdin (at most two minutes).
  pollfd fd{0, POLLIN, 0};
  ::poll(&fd, 1, 120000);
  in.SetDataAvailable(nullptr, nullptr);
  return 0;
}

}  // namespace mdock::bench
