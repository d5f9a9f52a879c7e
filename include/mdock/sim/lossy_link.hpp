// A one-way radio link that loses some messages and delays the rest (the features link
// from the child to the mother). Seeded; messages can arrive out of order when delays
// exceed the send interval, as on a real link.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mdock/util/random.hpp"

namespace mdock::sim {

// Every message sent is exactly one of: lost, delivered, or still in flight (sent, not yet
// due): sent == lost + delivered + in_flight at any moment.
struct LinkStats {
  std::uint64_t sent = 0;
  std::uint64_t lost = 0;
  std::uint64_t delivered = 0;
  std::uint64_t in_flight = 0;  // sent and not lost, not yet delivered (at the end of a run)
};

template <class Message>
class LossyLink {
 public:
  LossyLink(double loss_probability, double delay_min_s, double delay_max_s, std::uint64_t seed)
      : loss_(loss_probability),
        delay_min_s_(delay_min_s),
        delay_max_s_(delay_max_s),
        random_(seed) {
    in_flight_.reserve(64);
  }

  void Send(double now_s, const Message& message) {
    ++stats_.sent;
    // Both draws always happen, so one message's fate does not shift the next one's.
    const bool lost = random_.Chance(loss_);
    const double delay_s = random_.Uniform(delay_min_s_, delay_max_s_);
    if (lost) {
      ++stats_.lost;
      return;
    }
    in_flight_.push_back({now_s + delay_s, next_order_++, message});
  }

  // Calls on_message(message) for every message due by now_s, in arrival order.
  template <class OnMessage>
  void Deliver(double now_s, OnMessage&& on_message) {
    std::sort(in_flight_.begin(), in_flight_.end(), [](const InFlight& a, const InFlight& b) {
      return a.arrival_s != b.arrival_s ? a.arrival_s < b.arrival_s : a.order < b.order;
    });
    std::size_t due = 0;
    while (due < in_flight_.size() && in_flight_[due].arrival_s <= now_s) {
      on_message(in_flight_[due].message);
      ++stats_.delivered;
      ++due;
    }
    in_flight_.erase(in_flight_.begin(), in_flight_.begin() + static_cast<std::ptrdiff_t>(due));
  }

  LinkStats stats() const {
    LinkStats s = stats_;
    s.in_flight = in_flight_.size();
    return s;
  }

 private:
  struct InFlight {
    double arrival_s;
    std::uint64_t order;
    Message message;
  };
  double loss_;
  double delay_min_s_;
  double delay_max_s_;
  util::Random random_;
  std::uint64_t next_order_ = 0;
  std::vector<InFlight> in_flight_;
  LinkStats stats_;
};

}  // namespace mdock::sim
