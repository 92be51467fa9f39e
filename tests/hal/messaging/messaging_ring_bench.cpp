// Cost per message through a ring (push + pop, CRC both ways) for several payload sizes,
// and the CRC alone over the same sizes, side by side in one run.
#include <benchmark/benchmark.h>

#include <vector>

#include "hal/messaging/crc32.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/messaging/topic.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kCapacity = 64;

void BM_RingPushPop(benchmark::State& state) {
    const auto words = static_cast<std::uint16_t>(state.range(0));
    std::vector<std::uint32_t> memory(ring_words(kCapacity, kEnvelopeMaxPayloadWords));
    const SharedWindow window{memory.data(), memory.size()};
    format_ring(window, kCapacity, kEnvelopeMaxPayloadWords);
    RingProducer producer;
    RingConsumer consumer;
    producer.attach(window);
    consumer.attach(window);
    std::uint32_t payload[kEnvelopeMaxPayloadWords] = {};
    Message out;
    for (auto _ : state) {
        payload[0] += 1;
        benchmark::DoNotOptimize(producer.push(1, payload, words));
        benchmark::DoNotOptimize(consumer.pop(out));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * words * 4);
}
BENCHMARK(BM_RingPushPop)->Arg(0)->Arg(4)->Arg(16)->Arg(32);

void BM_TopicPublishRead(benchmark::State& state) {
    const auto words = static_cast<std::uint16_t>(state.range(0));
    std::vector<std::uint32_t> memory(topic_words(kEnvelopeMaxPayloadWords));
    const SharedWindow window{memory.data(), memory.size()};
    format_topic(window, kEnvelopeMaxPayloadWords);
    TopicWriter writer;
    TopicReader reader;
    writer.attach(window);
    reader.attach(window);
    std::uint32_t payload[kEnvelopeMaxPayloadWords] = {};
    Message out;
    TopicUpdate update;
    for (auto _ : state) {
        payload[0] += 1;
        benchmark::DoNotOptimize(writer.publish(1, payload, words));
        benchmark::DoNotOptimize(reader.read(out, update));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TopicPublishRead)->Arg(4)->Arg(16);

void BM_Crc32Envelope(benchmark::State& state) {
    const auto words = static_cast<std::size_t>(state.range(0));
    std::vector<std::uint32_t> data(2 + words, 0x5A5A5A5Au);
    for (auto _ : state) {
        benchmark::DoNotOptimize(crc32_words(data.data(), data.size()));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Crc32Envelope)->Arg(0)->Arg(4)->Arg(16)->Arg(32);

}  // namespace
}  // namespace mitpar::hal::messaging

BENCHMARK_MAIN();
