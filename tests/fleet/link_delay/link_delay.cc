// gf-link-delay: tc netem's "delay D J loss L%" in user space, for kernels built without netem
// (CONFIG_NET_SCH_NETEM), such as this machine's. Run inside a network namespace whose input
// packets an iptables rule hands to NFQUEUE queue Q:
//
//   iptables -A INPUT -p udp -j NFQUEUE --queue-num Q --queue-bypass
//   gf-link-delay --queue Q --delay-ms 50 --jitter-ms 10 --loss-percent 5 --seed 1
//
// Each packet is held for D + U(-J, J) ms (drawn per packet, seeded), then let through; packets
// whose draws cross come out in another order than they arrived, as with netem's jitter. With
// probability L% a packet is dropped instead. Verdicts are given one packet at a time, out of
// order. Where the queue is full the kernel lets packets through (fail-open). It only touches the
// namespace it runs in. It stops at SIGINT, SIGTERM or after --seconds, lets through whatever it
// still holds, and prints what it did.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <queue>
#include <random>
#include <set>
#include <vector>

#include <arpa/inet.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <sys/socket.h>

#include <CLI/CLI.hpp>
extern "C" {
#include <libnetfilter_queue/libnetfilter_queue.h>
}

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct Options {
  uint16_t queue = 0;
  double delay_ms = 50.0;
  double jitter_ms = 10.0;
  double loss_percent = 0.0;
  uint64_t seed = 1;
  double seconds = 0.0;  // 0: until a signal
};

// The packets held, released in order of their release times.
class DelayLine {
 public:
  explicit DelayLine(const Options& options) : options_(options), rng_(options.seed) {}

  void Arrive(nfq_q_handle* queue, uint32_t id) {
    ++arrived_;
    if (std::uniform_real_distribution<double>(0.0, 100.0)(rng_) < options_.loss_percent) {
      nfq_set_verdict(queue, id, NF_DROP, 0, nullptr);
      ++dropped_;
      return;
    }
    const double ms =
        std::max(0.0, options_.delay_ms + std::uniform_real_distribution<double>(
                                              -options_.jitter_ms, options_.jitter_ms)(rng_));
    delay_sum_ms_ += ms;
    const uint64_t order = arrived_;
    held_.push({Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double, std::milli>(ms)),
                id, order});
    held_orders_.insert(order);
  }

  // Lets through every packet due by `now` (all of them with `all`).
  void Release(nfq_q_handle* queue, Clock::time_point now, bool all = false) {
    while (!held_.empty() && (all || held_.top().release <= now)) {
      const Held h = held_.top();
      held_.pop();
      held_orders_.erase(h.order);
      if (!held_orders_.empty() && *held_orders_.begin() < h.order) ++reordered_;
      nfq_set_verdict(queue, h.id, NF_ACCEPT, 0, nullptr);
      ++passed_;
    }
  }

  // Milliseconds until the next release (at most `cap_ms`).
  int WaitMs(int cap_ms) const {
    if (held_.empty()) return cap_ms;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(held_.top().release - Clock::now());
    return static_cast<int>(std::clamp<int64_t>(left.count(), 0, cap_ms));
  }

  void Print() const {
    std::printf(
        "link-delay: %llu packets, %llu let through after %.1f ms on average, %llu dropped, %llu "
        "overtaken by a later one (delay %.0f ms +- %.0f ms, loss %.1f%%, seed %llu)\n",
        static_cast<unsigned long long>(arrived_), static_cast<unsigned long long>(passed_),
        arrived_ > dropped_ ? delay_sum_ms_ / static_cast<double>(arrived_ - dropped_) : 0.0,
        static_cast<unsigned long long>(dropped_), static_cast<unsigned long long>(reordered_),
        options_.delay_ms, options_.jitter_ms, options_.loss_percent,
        static_cast<unsigned long long>(options_.seed));
  }

 private:
  struct Held {
    Clock::time_point release;
    uint32_t id;
    uint64_t order;  // arrival order
    bool operator>(const Held& other) const { return release > other.release; }
  };
  Options options_;
  std::mt19937_64 rng_;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held_;
  std::set<uint64_t> held_orders_;
  uint64_t arrived_ = 0, passed_ = 0, dropped_ = 0, reordered_ = 0;
  double delay_sum_ms_ = 0.0;
};

int OnPacket(nfq_q_handle* queue, nfgenmsg*, nfq_data* packet, void* data) {
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(packet);
  if (header != nullptr) static_cast<DelayLine*>(data)->Arrive(queue, ntohl(header->packet_id));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Delays, reorders and drops the packets an iptables NFQUEUE rule hands over, like tc netem "
      "'delay D J loss L%', in the network namespace it runs in."};
  Options o;
  app.add_option("--queue", o.queue, "the NFQUEUE queue number");
  app.add_option("--delay-ms", o.delay_ms, "mean delay")->check(CLI::Range(0.0, 10000.0));
  app.add_option("--jitter-ms", o.jitter_ms, "each delay drawn uniformly within +- this")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--loss-percent", o.loss_percent, "packets dropped")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--seed", o.seed, "seed of the delays and losses");
  app.add_option("--seconds", o.seconds, "stop after this long (0: at SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  nfq_handle* handle = nfq_open();
  if (handle == nullptr) {
    std::fprintf(
        stderr,
        "gf-link-delay: cannot open netfilter queueing (root? CONFIG_NETFILTER_NETLINK_QUEUE?)\n");
    return 1;
  }
  DelayLine line(o);
  nfq_q_handle* queue = nfq_create_queue(handle, o.queue, &OnPacket, &line);
  if (queue == nullptr) {
    std::fprintf(stderr, "gf-link-delay: cannot bind queue %u (another program holds it?)\n",
                 o.queue);
    nfq_close(handle);
    return 1;
  }
  nfq_set_mode(queue, NFQNL_COPY_META, 0);
  nfq_set_queue_maxlen(queue, 8192);
  nfq_set_queue_flags(queue, NFQA_CFG_F_FAIL_OPEN, NFQA_CFG_F_FAIL_OPEN);
  const int fd = nfq_fd(handle);
  const int one = 1;
  setsockopt(fd, SOL_NETLINK, NETLINK_NO_ENOBUFS, &one, sizeof(one));
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::printf("link-delay: queue %u, delay %.0f ms +- %.0f ms, loss %.1f%%, seed %llu\n", o.queue,
              o.delay_ms, o.jitter_ms, o.loss_percent, static_cast<unsigned long long>(o.seed));
  std::fflush(stdout);

  const auto start = Clock::now();
  std::vector<char> buffer(1 << 16);
  while (!g_stop &&
         (o.seconds <= 0.0 || Clock::now() - start < std::chrono::duration<double>(o.seconds))) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, line.WaitMs(100)) > 0 && (p.revents & POLLIN) != 0) {
      const ssize_t n = recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (n > 0) nfq_handle_packet(handle, buffer.data(), static_cast<int>(n));
    }
    line.Release(queue, Clock::now());
  }
  line.Release(queue, Clock::now(), /*all=*/true);
  line.Print();
  nfq_destroy_queue(queue);
  nfq_close(handle);
  return 0;
}
