// Encoding of the cosim messages: round trips keep every bit, the layout is the documented one
// (docs/cosim-protocol.md), and malformed frames are refused with the fault that names them.

#include "cargodyn/cosim/protocol.hpp"

#include <gtest/gtest.h>

#include "unit/cosim/spring_mass_cargo.hpp"
#include <bit>
#include <cmath>
#include <limits>

namespace cargodyn::cosim {
namespace {

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

void expect_same_bits(const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << "component " << i;
}

void expect_same_bits(const Mat3& a, const Mat3& b) {
    for (int i = 0; i < 9; ++i) EXPECT_EQ(bits(a.data()[i]), bits(b.data()[i])) << "entry " << i;
}

void expect_same_bits(const TankMotion& a, const TankMotion& b) {
    expect_same_bits(a.position, b.position);
    expect_same_bits(a.rotation_tank_to_world, b.rotation_tank_to_world);
    expect_same_bits(a.velocity, b.velocity);
    expect_same_bits(a.angular_velocity, b.angular_velocity);
    expect_same_bits(a.acceleration, b.acceleration);
    expect_same_bits(a.angular_acceleration, b.angular_acceleration);
}

Frame round_trip(const std::vector<std::uint8_t>& frame) {
    return decode_frame(frame, default_max_state_size);
}

ErrorCode fault_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const ProtocolFault& e) {
        return e.code();
    }
    ADD_FAILURE() << "no ProtocolFault thrown";
    return ErrorCode::connection_closed;
}

TEST(Crc32, MatchesTheStandardCheckValue) {
    // CRC-32/ISO-HDLC check value of "123456789" (the one zlib and Python's zlib.crc32 give)
    const std::string text = "123456789";
    const std::span bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    EXPECT_EQ(crc32(bytes), 0xCBF43926u);
    EXPECT_EQ(crc32(bytes.subspan(4), crc32(bytes.first(4))), 0xCBF43926u);
}

TEST(Protocol, FrameLayoutIsLittleEndianMagicTypeFlagsLengthPayloadCrc) {
    const std::vector<std::uint8_t> payload = {0xAA, 0xBB, 0xCC};
    const auto frame = encode_frame(MessageType::state, payload);
    ASSERT_EQ(frame.size(), frame_header_size + 3 + frame_trailer_size);
    const std::vector<std::uint8_t> header(frame.begin(), frame.begin() + 12);
    EXPECT_EQ(header, (std::vector<std::uint8_t>{'C', 'D', 'Y', 'N', 6, 0, 0, 0, 3, 0, 0, 0}));
    EXPECT_EQ(frame[12], 0xAA);
    const std::uint32_t crc = crc32(std::span(frame).first(15));
    EXPECT_EQ(frame[15], crc & 0xFF);
    EXPECT_EQ(frame[18], crc >> 24);
}

TEST(Protocol, HelloAndShutdownMatchTheDocumentedExample) {
    // the bytes of the annotated exchange in docs/cosim-protocol.md (written there by
    // tools/cosim_client_example.py --trace): the C++ encoder gives the same bytes
    const std::vector<std::uint8_t> hello = {
        0x43, 0x44, 0x59, 0x4e, 0x01, 0x00, 0x00, 0x00, 0x28, 0x00, 0x00, 0x00, 0x01, 0x00,
        0x00, 0x00, 0x53, 0x49, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x77, 0x6f, 0x72, 0x6c,
        0x64, 0x2f, 0x74, 0x61, 0x6e, 0x6b, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xfc, 0xa9,
        0xf1, 0xd2, 0x4d, 0x62, 0x50, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x4f, 0x79, 0xc1, 0x5b};
    EXPECT_EQ(encode(Hello{}), hello);
    const std::vector<std::uint8_t> shutdown = {0x43, 0x44, 0x59, 0x4e, 0x09, 0x00, 0x00, 0x00,
                                                0x00, 0x00, 0x00, 0x00, 0x3e, 0xa7, 0xa7, 0x16};
    EXPECT_EQ(encode_bytes(MessageType::shutdown), shutdown);
    const std::vector<std::uint8_t> goodbye = {0x43, 0x44, 0x59, 0x4e, 0x0a, 0x00, 0x00, 0x00,
                                               0x00, 0x00, 0x00, 0x00, 0xdd, 0xa0, 0x28, 0x98};
    EXPECT_EQ(encode_bytes(MessageType::goodbye), goodbye);
}

TEST(Protocol, DoublesTravelAsRawIeeeBitsLittleEndian) {
    WrenchReply r;
    r.sequence = 0x0102030405060708ull;
    r.time = 1.0;  // 0x3FF0000000000000
    const auto frame = encode(r);
    const std::size_t p = frame_header_size;
    EXPECT_EQ(frame[p + 0], 0x08);
    EXPECT_EQ(frame[p + 7], 0x01);
    EXPECT_EQ(frame[p + 8 + 6], 0xF0);
    EXPECT_EQ(frame[p + 8 + 7], 0x3F);
}

TEST(Protocol, AdvanceRoundTripKeepsEveryBit) {
    AdvanceRequest a;
    a.sequence = 123456789012345ull;
    a.interval = testing::braking_interval(37, 1e-3);
    a.interval.begin.velocity.y() = -0.0;  // the sign of zero survives
    a.interval.end.angular_velocity.z() = std::numeric_limits<double>::denorm_min();
    a.interval.end.position.z() = std::nextafter(1.5, 2.0);
    const auto frame = encode(a);
    EXPECT_EQ(frame.size(), frame_header_size + advance_payload_size + frame_trailer_size);
    const Frame f = round_trip(frame);
    ASSERT_EQ(f.type, MessageType::advance);
    const AdvanceRequest b = decode_advance(f.payload, "test");
    EXPECT_EQ(b.sequence, a.sequence);
    EXPECT_EQ(bits(b.interval.t_begin), bits(a.interval.t_begin));
    EXPECT_EQ(bits(b.interval.t_end), bits(a.interval.t_end));
    expect_same_bits(a.interval.begin, b.interval.begin);
    expect_same_bits(a.interval.end, b.interval.end);
    EXPECT_TRUE(std::signbit(b.interval.begin.velocity.y()));
}

TEST(Protocol, RotationIsSentRowByRow) {
    AdvanceRequest a;
    a.interval.begin.rotation_tank_to_world << 1, 2, 3, 4, 5, 6, 7, 8, 9;
    const auto frame = encode(a);
    // begin motion starts at payload offset 24, its rotation 24 bytes later; entry (0, 1) next
    const std::size_t r01 = frame_header_size + 24 + 24 + 8;
    const double value = std::bit_cast<double>([&] {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t{frame[r01 + i]} << (8 * i);
        return v;
    }());
    EXPECT_EQ(value, 2.0);
}

TEST(Protocol, HandshakeRoundTrips) {
    Hello h;
    h.exchange_interval = 5e-4;
    h.token = "a shared secret";
    const Frame fh = round_trip(encode(h));
    ASSERT_EQ(fh.type, MessageType::hello);
    const Hello h2 = decode_hello(fh.payload, "test");
    EXPECT_EQ(h2.version, protocol_version);
    EXPECT_EQ(h2.units, "SI");
    EXPECT_EQ(h2.frames, "world/tank");
    EXPECT_EQ(bits(h2.exchange_interval), bits(5e-4));
    EXPECT_EQ(h2.token, h.token);

    Welcome w;
    w.exchange_interval = 1e-3;
    w.time_step = 2e-5;
    w.time = 3.25;
    w.properties.mass = 5321.5;
    w.properties.centre_of_gravity = Vec3(0.1, -0.2, 0.9);
    w.properties.inertia << 10, 0.5, 0.25, 0.5, 20, 0.125, 0.25, 0.125, 30;
    w.properties.particles = 4000000000ull;
    const auto frame = encode(w);
    EXPECT_EQ(frame.size(), frame_header_size + welcome_payload_size + frame_trailer_size);
    const Welcome w2 = decode_welcome(round_trip(frame).payload, "test");
    EXPECT_EQ(w2.version, protocol_version);
    EXPECT_EQ(bits(w2.exchange_interval), bits(w.exchange_interval));
    EXPECT_EQ(bits(w2.time_step), bits(w.time_step));
    EXPECT_EQ(bits(w2.time), bits(w.time));
    EXPECT_EQ(bits(w2.properties.mass), bits(w.properties.mass));
    expect_same_bits(w2.properties.centre_of_gravity, w.properties.centre_of_gravity);
    expect_same_bits(w2.properties.inertia, w.properties.inertia);
    EXPECT_EQ(w2.properties.particles, w.properties.particles);
}

TEST(Protocol, RepliesAndErrorsRoundTrip) {
    WrenchReply r;
    r.sequence = 7;
    r.time = 0.007;
    r.wrench.force = Vec3(-7000.123, 1e-300, -11772.0);
    r.wrench.torque = Vec3(1.0 / 3.0, -2.0 / 3.0, 5e10);
    const WrenchReply r2 = decode_wrench(round_trip(encode(r)).payload, "test");
    EXPECT_EQ(r2.sequence, 7u);
    EXPECT_EQ(bits(r2.time), bits(r.time));
    expect_same_bits(r2.wrench.force, r.wrench.force);
    expect_same_bits(r2.wrench.torque, r.wrench.torque);

    EXPECT_EQ(bits(decode_restored(round_trip(encode(RestoredReply{2.5})).payload, "t").time),
              bits(2.5));

    const ErrorMessage e = decode_error(
        round_trip(encode(ErrorMessage{ErrorCode::wrong_token, "no entry"})).payload, "t");
    EXPECT_EQ(e.code, ErrorCode::wrong_token);
    EXPECT_EQ(e.message, "no entry");

    const std::vector<std::uint8_t> state(100000, 0x5A);
    const Frame s = round_trip(encode_bytes(MessageType::state, state));
    EXPECT_EQ(s.type, MessageType::state);
    EXPECT_EQ(s.payload, state);
    EXPECT_TRUE(round_trip(encode_bytes(MessageType::shutdown)).payload.empty());
}

TEST(Protocol, LongErrorMessageIsCutToTheLimit) {
    const ErrorMessage e{ErrorCode::model_error, std::string(10000, 'x')};
    const ErrorMessage e2 = decode_error(round_trip(encode(e)).payload, "t");
    EXPECT_EQ(e2.message.size(), max_error_message_size);
}

TEST(Protocol, GarbledMagicIsABadFrame) {
    auto frame = encode_bytes(MessageType::shutdown);
    frame[0] = 'G';
    EXPECT_EQ(fault_of([&] { round_trip(frame); }), ErrorCode::bad_frame);
    try {
        round_trip(frame);
    } catch (const ProtocolFault& e) {
        EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos) << e.what();
    }
}

TEST(Protocol, EveryFlippedBitIsCaughtByTheChecksum) {
    const auto good = encode(WrenchReply{});
    // flip each bit of the payload and of the checksum in turn
    for (std::size_t byte = frame_header_size; byte < good.size(); ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
            auto frame = good;
            frame[byte] ^= static_cast<std::uint8_t>(1u << bit);
            EXPECT_EQ(fault_of([&] { round_trip(frame); }), ErrorCode::bad_frame)
                << "byte " << byte << " bit " << bit;
        }
    }
}

TEST(Protocol, OversizedLengthIsRefusedFromTheHeaderAlone) {
    // a header declaring a 4 GiB - 1 payload, with no payload behind it
    std::vector<std::uint8_t> header = {'C', 'D', 'Y', 'N', 6, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF};
    const FrameHeader h = parse_frame_header(std::span<const std::uint8_t, 12>(header.data(), 12));
    EXPECT_EQ(h.length, 0xFFFFFFFFu);
    EXPECT_EQ(fault_of([&] { check_frame_header(h, 1 << 20, "test"); }),
              ErrorCode::oversized_frame);
    // a fixed-size message longer than its size is oversized as well
    FrameHeader advance{frame_magic, 3, 0, advance_payload_size + 1};
    EXPECT_EQ(fault_of([&] { check_frame_header(advance, 1 << 20, "test"); }),
              ErrorCode::oversized_frame);
}

TEST(Protocol, UnknownTypeAndFlagsAreBadFrames) {
    EXPECT_EQ(fault_of([&] {
                  check_frame_header({frame_magic, 12, 0, 0}, 1024, "t");
              }),
              ErrorCode::bad_frame);
    EXPECT_EQ(fault_of([&] {
                  check_frame_header({frame_magic, 0, 0, 0}, 1024, "t");
              }),
              ErrorCode::bad_frame);
    EXPECT_EQ(fault_of([&] {
                  check_frame_header({frame_magic, 9, 1, 0}, 1024, "t");
              }),
              ErrorCode::bad_frame);
}

TEST(Protocol, TruncatedBufferIsATruncatedFrame) {
    const auto frame = encode(WrenchReply{});
    for (std::size_t n : {std::size_t{0}, std::size_t{11}, std::size_t{40}, frame.size() - 1}) {
        const std::span part(frame.data(), n);
        EXPECT_EQ(fault_of([&] { decode_frame(part, 1024); }), ErrorCode::truncated_frame)
            << n << " bytes";
    }
}

TEST(Protocol, WrongPayloadLengthIsABadFrame) {
    const std::vector<std::uint8_t> short_payload(advance_payload_size - 8, 0);
    EXPECT_EQ(fault_of([&] { decode_advance(short_payload, "t"); }), ErrorCode::bad_frame);
    EXPECT_EQ(fault_of([&] { decode_welcome(std::vector<std::uint8_t>(100), "t"); }),
              ErrorCode::bad_frame);
    // a hello whose token length disagrees with the payload
    auto hello = encode(Hello{});
    Frame f = round_trip(hello);
    f.payload[36] = 5;
    EXPECT_EQ(fault_of([&] { decode_hello(f.payload, "t"); }), ErrorCode::bad_frame);
}

TEST(Protocol, VersionIsReadBeforeTheRestOfAHello) {
    // a hello of a future version with a different layout: the version is still readable
    std::vector<std::uint8_t> payload = {2, 0, 0, 0, 1, 2, 3};
    EXPECT_EQ(peek_version(payload, MessageType::hello, "t"), 2u);
    EXPECT_EQ(fault_of([&] { decode_hello(payload, "t"); }), ErrorCode::bad_frame);
}

}  // namespace
}  // namespace cargodyn::cosim
