// A ring between a producer and a consumer, and a peer (or the bus) that may write any word
// of it: the input is a ring's size, then steps: push a message, pop one, restart the
// consumer, store a word anywhere in the ring, or make a slot's CRC good again over
// whatever is in it. Until a word is stored from outside, the consumer delivers exactly
// what was pushed, in order, once; whatever is stored, it delivers only messages that fit
// the slots, never more than the ring could hold, and neither end reads outside the ring.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "hal/messaging/envelope.hpp"
#include "hal/messaging/ring.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace msg = mitpar::hal::messaging;
using mitpar::hal::SharedWindow;
using mitpar::hal::Status;

namespace {

class Input {
  public:
    Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return at_ == size_; }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint32_t word() {
        std::uint32_t w = 0;
        for (int i = 0; i < 4; ++i)
            w = w << 8 | byte();
        return w;
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

struct Sent {
    std::uint16_t type;
    std::vector<std::uint32_t> payload;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2 || size > 4096)
        return 0;
    Input in(data, size);
    const std::uint32_t capacity = 1u << (in.byte() % 5);
    const std::size_t max_payload = 1 + in.byte() % 8;
    std::vector<std::uint32_t> words(msg::ring_words(capacity, max_payload));
    const SharedWindow ring{words.data(), words.size()};
    MITPAR_FUZZ_CHECK(msg::format_ring(ring, capacity, max_payload) == Status::kOk);

    msg::RingProducer producer;
    msg::RingConsumer consumer;
    MITPAR_FUZZ_CHECK(producer.attach(ring) == Status::kOk);
    MITPAR_FUZZ_CHECK(consumer.attach(ring) == Status::kOk);
    const std::size_t slot_words = consumer.geometry().slot_words;

    std::deque<Sent> in_flight;
    bool damaged = false;
    while (!in.empty()) {
        switch (in.byte() % 5) {
            case 0: {  // push
                Sent sent{static_cast<std::uint16_t>(in.byte() << 8 | in.byte()), {}};
                sent.payload.resize(in.byte() % (max_payload + 2));
                for (std::uint32_t& w : sent.payload)
                    w = in.word();
                const Status status =
                    producer.push(sent.type, sent.payload.data(),
                                  static_cast<std::uint16_t>(sent.payload.size()));
                if (sent.payload.size() > max_payload) {
                    MITPAR_FUZZ_CHECK(status == Status::kInvalidArgument);
                } else if (!damaged) {
                    MITPAR_FUZZ_CHECK(
                        status == (in_flight.size() < capacity ? Status::kOk : Status::kOverflow));
                }
                if (status == Status::kOk)
                    in_flight.push_back(sent);
                break;
            }
            case 1: {  // pop
                msg::Message out;
                const Status status = consumer.pop(out);
                if (status == Status::kOk) {
                    MITPAR_FUZZ_CHECK(out.length <= max_payload);
                }
                if (damaged)
                    break;
                if (in_flight.empty()) {
                    MITPAR_FUZZ_CHECK(status == Status::kNotReady);
                    break;
                }
                MITPAR_FUZZ_CHECK(status == Status::kOk);
                const Sent& sent = in_flight.front();
                MITPAR_FUZZ_CHECK(out.type == sent.type && out.length == sent.payload.size());
                for (std::size_t i = 0; i < sent.payload.size(); ++i)
                    MITPAR_FUZZ_CHECK(out.payload[i] == sent.payload[i]);
                in_flight.pop_front();
                break;
            }
            case 2: {  // the consumer restarts
                const Status status = consumer.attach(ring);
                MITPAR_FUZZ_CHECK(damaged || status == Status::kOk);
                break;
            }
            case 3: {  // a store from outside
                const std::size_t index = (in.byte() << 8 | in.byte()) % words.size();
                words[index] = in.word();
                damaged = true;
                break;
            }
            case 4: {  // a slot's CRC made good over what it holds
                const std::size_t slot = in.byte() % capacity;
                std::uint32_t* envelope = &words[msg::kRingControlWords + slot * slot_words];
                const std::size_t length = (envelope[0] >> 8) & 0xFF;
                if (msg::kEnvelopeOverheadWords + length <= slot_words) {
                    const std::uint32_t crc = msg::envelope_crc(
                        envelope[0], envelope[1], &envelope[msg::kEnvelopePayloadWord], length);
                    damaged = damaged || crc != envelope[msg::kEnvelopeCrcWord];
                    envelope[msg::kEnvelopeCrcWord] = crc;
                }
                break;
            }
        }
        MITPAR_FUZZ_CHECK(consumer.pending() <= capacity);
    }
    return 0;
}
