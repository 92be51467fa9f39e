#include "firmware/protocol/messages.hpp"

#include <bit>
#include <type_traits>

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/crc32.hpp"

namespace mitpar::protocol {

using hal::Status;
using hal::messaging::Message;

namespace {

// One field list per message (fields() below) drives both directions: WordWriter takes
// const fields, WordReader fills them and checks enum ranges. Their one-word steps are
// always inlined: a call per word costs more than the word (the senders run on the ticks).
class WordWriter {
  public:
    explicit WordWriter(std::uint32_t* out) : out_(out) {}
    [[gnu::always_inline]] void u32(std::uint32_t value) { out_[at_++] = value; }
    [[gnu::always_inline]] void f32(float value) { u32(std::bit_cast<std::uint32_t>(value)); }
    [[gnu::always_inline]] void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
    [[gnu::always_inline]] void u64(std::uint64_t value) {
        u32(static_cast<std::uint32_t>(value >> 32));
        u32(static_cast<std::uint32_t>(value));
    }
    template <typename E>
    [[gnu::always_inline]] void enumeration(const E& value, std::uint32_t, std::uint32_t) {
        u32(static_cast<std::uint32_t>(value));
    }
    template <std::size_t N>
    void bytes(const std::uint8_t (&data)[N]) {
        static_assert(N % 4 == 0);
        for (std::size_t i = 0; i < N; i += 4) {
            u32((static_cast<std::uint32_t>(data[i]) << 24) |
                (static_cast<std::uint32_t>(data[i + 1]) << 16) |
                (static_cast<std::uint32_t>(data[i + 2]) << 8) | data[i + 3]);
        }
    }
    std::size_t words() const { return at_; }

  private:
    std::uint32_t* out_;
    std::size_t at_ = 0;
};

class WordReader {
  public:
    explicit WordReader(const Message& in) : in_(in) {}
    [[gnu::always_inline]] void u32(std::uint32_t& value) { value = in_.payload[at_++]; }
    [[gnu::always_inline]] void f32(float& value) {
        value = std::bit_cast<float>(in_.payload[at_++]);
    }
    [[gnu::always_inline]] void i32(std::int32_t& value) {
        value = static_cast<std::int32_t>(in_.payload[at_++]);
    }
    [[gnu::always_inline]] void u64(std::uint64_t& value) {
        const std::uint64_t high = in_.payload[at_++];
        value = (high << 32) | in_.payload[at_++];
    }
    template <typename E>
    [[gnu::always_inline]] void enumeration(E& value, std::uint32_t lowest, std::uint32_t highest) {
        const std::uint32_t word = in_.payload[at_++];
        ok_ = ok_ && word >= lowest && word <= highest;
        value = static_cast<E>(static_cast<std::underlying_type_t<E>>(word));
    }
    template <std::size_t N>
    void bytes(std::uint8_t (&data)[N]) {
        for (std::size_t i = 0; i < N; i += 4) {
            const std::uint32_t word = in_.payload[at_++];
            data[i] = static_cast<std::uint8_t>(word >> 24);
            data[i + 1] = static_cast<std::uint8_t>(word >> 16);
            data[i + 2] = static_cast<std::uint8_t>(word >> 8);
            data[i + 3] = static_cast<std::uint8_t>(word);
        }
    }
    bool ok() const { return ok_; }

  private:
    const Message& in_;
    std::size_t at_ = 0;
    bool ok_ = true;
};

template <typename Io, typename W>
void wrench(Io& io, W& w) {
    io.f32(w.fx);
    io.f32(w.fy);
    io.f32(w.fz);
    io.f32(w.mx);
    io.f32(w.my);
    io.f32(w.mz);
}

template <typename Io, typename B>
void board(Io& io, B& id) {
    io.enumeration(id, 0, hal::kBoardCount - 1);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, SetPoint> {
    io.u32(m.move_id);
    io.enumeration(m.frame, 0, 1);
    io.f32(m.grip_x_in);
    io.f32(m.grip_z_in);
    io.f32(m.grip_theta_rad);
    for (auto& value : m.axis) {
        io.f32(value);
    }
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, ServoStatus> {
    io.u32(m.tick);
    io.u32(m.move_id);
    for (auto& value : m.position) {
        io.f32(value);
    }
    for (auto& value : m.following_error) {
        io.f32(value);
    }
    io.u32(m.amplifiers_enabled);
    io.u32(m.faults);
    io.u32(m.trip_resets);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, ForceSample> {
    io.u32(m.sample);
    wrench(io, m.wrench);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, Settled> {
    io.u32(m.move_id);
    wrench(io, m.mean);
    wrench(io, m.d_dz);
    io.f32(m.z_in);
    io.u32(m.samples);
    io.f32(m.grip_x_in);
    io.f32(m.grip_z_in);
    io.f32(m.grip_theta_rad);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, MoveDone> {
    io.u32(m.move_id);
    io.f32(m.commanded_z_in);
    io.f32(m.grip_x_in);
    io.f32(m.grip_z_in);
    io.f32(m.grip_theta_rad);
    io.u32(m.tick);
    io.u32(m.flags);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, ForceCommand> {
    io.enumeration(m.op, 1, 1);
    io.u32(m.assembly);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, OffsetResetDone> {
    io.u32(m.assembly);
    io.enumeration(m.result, 0, 1);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, Abort> {
    io.enumeration(m.reason, 1, static_cast<std::uint32_t>(AbortReason::kMoveRejected));
    board(io, m.source);
    io.enumeration(m.component, 0, static_cast<std::uint32_t>(Component::kLink));
    io.f32(m.value);
    io.f32(m.limit);
    io.u32(m.move_id);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, Heartbeat> {
    board(io, m.board);
    io.u32(m.counter);
    io.u32(m.flags);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, AssemblyRecord> {
    io.u32(m.number);
    io.enumeration(m.outcome, 1, static_cast<std::uint32_t>(AssemblyOutcome::kStarted));
    io.enumeration(m.reason, 0, static_cast<std::uint32_t>(AssemblyReason::kMoveRejected));
    io.u32(m.necessary_x_moves);
    io.u32(m.total_x_moves);
    io.u32(m.new_states);
    io.u32(m.states_visited);
    io.u32(m.branch_points);
    io.u64(m.sim_duration_us);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, ProbeRecord> {
    io.u32(m.number);
    io.u32(m.step);
    io.enumeration(m.outcome, 1, static_cast<std::uint32_t>(ProbeOutcome::kAborted));
    io.enumeration(m.reason, 0, static_cast<std::uint32_t>(AssemblyReason::kNoAnswer));
    io.f32(m.x_in);
    io.f32(m.z_in);
    io.f32(m.theta_rad);
    io.f32(m.fx);
    io.f32(m.fz);
    io.f32(m.ftheta);
    io.f32(m.dfx_dz);
    io.f32(m.dfz_dz);
    io.f32(m.dftheta_dz);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, TableChunk> {
    io.enumeration(m.op, 1, 4);
    io.u32(m.generation);
    io.u32(m.offset);
    io.u32(m.bytes);
    io.u32(m.crc);
    io.bytes(m.data);
}

template <typename Io, typename M>
void fields(Io& io, M& m) requires std::is_same_v<std::remove_const_t<M>, BranchPointRecord> {
    io.u32(m.assembly);
    io.u32(m.index);
    io.u32(m.key_count);
    for (auto& value : m.key) {
        io.i32(value);
    }
    io.i32(m.net_x);
    io.i32(m.net_theta);
    io.i32(m.distance);
    io.i32(m.first_x_direction);
    io.i32(m.theta_direction_first_x);
    io.i32(m.theta_direction_second_x);
    io.u32(m.flags);
}

template <typename M>
void encode_fields(const M& in, Message& out) {
    static_assert(M::kWords <= kChannelPayloadWords);
    WordWriter writer(out.payload);
    fields(writer, in);
    out.type = static_cast<std::uint16_t>(M::kType);
    out.length = static_cast<std::uint16_t>(writer.words());
}

template <typename M>
Status decode_fields(const Message& in, M& out) {
    if (in.type != static_cast<std::uint16_t>(M::kType) || in.length != M::kWords) {
        return Status::kCorrupt;
    }
    WordReader reader(in);
    fields(reader, out);
    return reader.ok() ? Status::kOk : Status::kCorrupt;
}

bool carries_data(TableOp op) {
    return op == TableOp::kStore || op == TableOp::kLoadData;
}

}  // namespace

std::uint32_t chunk_data_crc(const TableChunk& chunk) {
    const std::size_t bytes = chunk.bytes < kTableChunkBytes ? chunk.bytes : kTableChunkBytes;
    return hal::messaging::crc32_bytes(chunk.data, bytes);
}

void encode(const SetPoint& in, Message& out) {
    encode_fields(in, out);
}
void encode(const ServoStatus& in, Message& out) {
    encode_fields(in, out);
}
void encode(const ForceSample& in, Message& out) {
    encode_fields(in, out);
}
void encode(const Settled& in, Message& out) {
    encode_fields(in, out);
}
void encode(const Abort& in, Message& out) {
    encode_fields(in, out);
}
void encode(const Heartbeat& in, Message& out) {
    encode_fields(in, out);
}
void encode(const AssemblyRecord& in, Message& out) {
    encode_fields(in, out);
}
void encode(const TableChunk& in, Message& out) {
    encode_fields(in, out);
}
void encode(const BranchPointRecord& in, Message& out) {
    encode_fields(in, out);
}

void encode(const MoveDone& in, Message& out) {
    encode_fields(in, out);
}
void encode(const ForceCommand& in, Message& out) {
    encode_fields(in, out);
}
void encode(const OffsetResetDone& in, Message& out) {
    encode_fields(in, out);
}
void encode(const ProbeRecord& in, Message& out) {
    encode_fields(in, out);
}

template <typename M>
void encode(const M& in, Words<M>& out) {
    static_assert(M::kWords <= kChannelPayloadWords);
    WordWriter writer(out.payload);
    fields(writer, in);
}
template void encode(const SetPoint&, Words<SetPoint>&);
template void encode(const ServoStatus&, Words<ServoStatus>&);
template void encode(const ForceSample&, Words<ForceSample>&);
template void encode(const Settled&, Words<Settled>&);
template void encode(const Abort&, Words<Abort>&);
template void encode(const Heartbeat&, Words<Heartbeat>&);
template void encode(const AssemblyRecord&, Words<AssemblyRecord>&);
template void encode(const TableChunk&, Words<TableChunk>&);
template void encode(const BranchPointRecord&, Words<BranchPointRecord>&);
template void encode(const OffsetResetDone&, Words<OffsetResetDone>&);
template void encode(const ForceCommand&, Words<ForceCommand>&);
template void encode(const MoveDone&, Words<MoveDone>&);
template void encode(const ProbeRecord&, Words<ProbeRecord>&);

Status decode(const Message& in, SetPoint& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, ServoStatus& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, ForceSample& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, Settled& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, Abort& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, Heartbeat& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, AssemblyRecord& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, MoveDone& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, ForceCommand& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, OffsetResetDone& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, ProbeRecord& out) {
    return decode_fields(in, out);
}
Status decode(const Message& in, BranchPointRecord& out) {
    if (const Status status = decode_fields(in, out); status != Status::kOk) {
        return status;
    }
    return out.key_count <= kBranchKeySlots ? Status::kOk : Status::kCorrupt;
}

Status decode(const Message& in, TableChunk& out) {
    if (const Status status = decode_fields(in, out); status != Status::kOk) {
        return status;
    }
    if (carries_data(out.op) && (out.bytes > kTableChunkBytes || chunk_data_crc(out) != out.crc)) {
        return Status::kCorrupt;
    }
    return Status::kOk;
}

}  // namespace mitpar::protocol
