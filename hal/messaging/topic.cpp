#include "hal/messaging/topic.hpp"

#include "hal/messaging/fence.hpp"

namespace mitpar::hal::messaging {
namespace {

// Generation 0 is reserved for "never written": the writer steps over it on wrap.
std::uint32_t next_generation(std::uint32_t generation) {
    const std::uint32_t next = (generation | 1u) + 1u;
    return next == 0 ? 2u : next;
}

}  // namespace

Status format_topic(SharedWindow window, std::size_t max_payload_words) {
    if (max_payload_words > kEnvelopeMaxPayloadWords) {
        return Status::kInvalidArgument;
    }
    const std::size_t words = topic_words(max_payload_words);
    if (window.words == nullptr || window.word_count < words) {
        return Status::kOverflow;
    }
    for (std::size_t i = words; i-- > 0;) {
        window.store(i, 0);
    }
    return Status::kOk;
}

Status TopicWriter::attach(SharedWindow window) {
    if (window.words == nullptr || window.word_count < topic_words(0)) {
        attached_ = false;
        return Status::kInvalidArgument;
    }
    window_ = window;
    generation_ = window.load(kTopicGenerationWord);
    attached_ = true;
    return Status::kOk;
}

Status TopicWriter::publish(std::uint16_t type, const std::uint32_t* payload,
                            std::uint16_t length) {
    if (!attached_) {
        return Status::kNotReady;
    }
    const SharedWindow envelope = window_.slice(kTopicEnvelopeWord, window_.word_count - 1);
    if (length > kEnvelopeMaxPayloadWords || envelope.word_count < envelope_words(length)) {
        return Status::kInvalidArgument;
    }
    const std::uint32_t done = next_generation(generation_);
    window_.store(kTopicGenerationWord, done - 1);  // odd: writing
    publish_fence();
    const Status written = write_envelope(envelope, type, done, payload, length);
    publish_fence();
    window_.store(kTopicGenerationWord, done);
    generation_ = done;
    return written;
}

Status TopicReader::attach(SharedWindow window) {
    if (window.words == nullptr || window.word_count < topic_words(0)) {
        attached_ = false;
        return Status::kInvalidArgument;
    }
    window_ = window;
    last_generation_ = 0;
    verified_ = {};
    attached_ = true;
    return Status::kOk;
}

Status TopicReader::read(Message& out, TopicUpdate& update) {
    if (!attached_) {
        return Status::kNotReady;
    }
    const SharedWindow envelope = window_.slice(kTopicEnvelopeWord, window_.word_count - 1);
    for (unsigned attempt = 0; attempt < kMaxAttempts; ++attempt) {
        const std::uint32_t before = window_.load(kTopicGenerationWord);
        if (before == 0) {
            return Status::kNotReady;
        }
        if ((before & 1u) != 0) {
            ++stats_.retries;
            continue;
        }
        consume_fence();
        const Status verdict = read_envelope(envelope, out, verified_);
        consume_fence();
        if (window_.load(kTopicGenerationWord) != before) {
            ++stats_.retries;
            continue;
        }
        if (verdict != Status::kOk || out.sequence != before) {
            ++stats_.corrupt;
            return Status::kCorrupt;
        }
        const auto ahead = static_cast<std::int32_t>(before - last_generation_);
        std::uint32_t updates = 0;
        if (last_generation_ == 0) {
            updates = before / 2;
        } else if (ahead < 0) {
            ++stats_.restarts;
            updates = 1;
        } else {
            updates = static_cast<std::uint32_t>(ahead) / 2;
            if (before < last_generation_) {
                --updates;  // stepped over the reserved generation 0
            }
        }
        update.generation = before;
        update.updates = updates;
        update.missed = updates > 1 ? updates - 1 : 0;
        stats_.missed += update.missed;
        ++stats_.reads;
        last_generation_ = before;
        return Status::kOk;
    }
    ++stats_.busy;
    return Status::kNotReady;
}

}  // namespace mitpar::hal::messaging
