// The 16-byte frame codec and stream parser (FALCON.md section 3), with hand-built frames.
#include "haptics/falcon_protocol.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace haptics::falcon {
namespace {

std::string Text(const Frame& frame) { return std::string(frame.begin(), frame.end()); }

Frame FromText(const std::string& text) {
  Frame frame{};
  for (size_t i = 0; i < kFrameSize && i < text.size(); ++i) {
    frame[i] = static_cast<uint8_t>(text[i]);
  }
  return frame;
}

TEST(FalconProtocol, CommandFrameByHand) {
  CommandFrame command;
  command.motor = {0x1234, -1, 0};
  command.flags = kFlagLedRed | kFlagLedGreen;
  // 0x1234 LS-nibble first: 4 3 2 1 -> E D C B; -1 = 0xFFFF -> PPPP; flags 0xA -> K; then 'A'
  EXPECT_EQ(Text(EncodeCommand(command)), "<EDCBPPPPAAAAKA>");
}

TEST(FalconProtocol, ReplyFrameByHand) {
  ReplyFrame reply;
  reply.encoder = {0x00FF, static_cast<int16_t>(0x8000), 0x7001};
  reply.buttons = kButtonPlus | kButtonCentre;  // 0x5
  reply.homed = kAllHomed;                      // bits 4-6 -> 0x70
  Frame frame = EncodeReply(reply);
  EXPECT_EQ(Text(frame).substr(0, 13), "<PPAAAAAIBAAH");
  EXPECT_EQ(frame[13], 0x41 + 0x75);
  EXPECT_EQ(frame[14], 'A');
  EXPECT_EQ(frame[15], '>');

  ReplyFrame back;
  ASSERT_TRUE(DecodeReply(frame.data(), &back));
  EXPECT_EQ(back.encoder[0], 0x00FF);
  EXPECT_EQ(back.encoder[1], -32768);
  EXPECT_EQ(back.encoder[2], 0x7001);
  EXPECT_EQ(back.buttons, 0x5);
  EXPECT_EQ(back.homed, 0x7);
}

TEST(FalconProtocol, RoundTripsOverTheWholeRange) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(-32768, 32767);
  for (int trial = 0; trial < 2000; ++trial) {
    CommandFrame command;
    ReplyFrame reply;
    for (int i = 0; i < 3; ++i) {
      command.motor[i] = static_cast<int16_t>(value(rng));
      reply.encoder[i] = static_cast<int16_t>(value(rng));
    }
    command.flags = static_cast<uint8_t>(trial & 0xF);
    reply.buttons = static_cast<uint8_t>(trial & 0xF);
    reply.homed = static_cast<uint8_t>((trial >> 4) & 0x7);
    CommandFrame command_back;
    ReplyFrame reply_back;
    ASSERT_TRUE(DecodeCommand(EncodeCommand(command).data(), &command_back));
    ASSERT_TRUE(DecodeReply(EncodeReply(reply).data(), &reply_back));
    EXPECT_EQ(command_back.motor, command.motor);
    EXPECT_EQ(command_back.flags, command.flags);
    EXPECT_EQ(reply_back.encoder, reply.encoder);
    EXPECT_EQ(reply_back.buttons, reply.buttons);
    EXPECT_EQ(reply_back.homed, reply.homed);
  }
}

TEST(FalconProtocol, DecodeRejectsMalformedFrames) {
  CommandFrame command;
  ReplyFrame reply;
  EXPECT_FALSE(DecodeCommand(FromText("<EDCBPPPPAAAAKA)").data(), &command));  // bad end
  EXPECT_FALSE(DecodeCommand(FromText("(EDCBPPPPAAAAKA>").data(), &command));  // bad start
  EXPECT_FALSE(DecodeCommand(FromText("<EDCBPPQPAAAAKA>").data(), &command));  // 'Q' > 'P'
  EXPECT_FALSE(DecodeCommand(FromText("<EDCB@PPPAAAAKA>").data(), &command));  // '@' < 'A'
  EXPECT_FALSE(DecodeReply(FromText("<EDCBPPPPAAAA<A>").data(), &reply));     // '<' inside
  Frame frame = EncodeReply(ReplyFrame{});
  frame[13] = 0xC1;  // more than 7 status bits
  EXPECT_FALSE(DecodeReply(frame.data(), &reply));
  // a reply's status byte is not a nibble, so it is no command
  ReplyFrame homed;
  homed.homed = kAllHomed;
  EXPECT_FALSE(DecodeCommand(EncodeReply(homed).data(), &command));
}

TEST(FalconProtocol, ParserKeepsPartialFramesAcrossAppends) {
  ReplyFrame reply;
  reply.encoder = {11, -22, 33};
  const Frame frame = EncodeReply(reply);
  FrameParser parser(FrameParser::Direction::kFromDevice);
  ReplyFrame out;
  for (size_t i = 0; i + 1 < frame.size(); ++i) {
    parser.Append(&frame[i], 1);
    EXPECT_FALSE(parser.NextReply(&out)) << "after byte " << i;
  }
  EXPECT_EQ(parser.pending(), kFrameSize - 1);
  parser.Append(&frame[kFrameSize - 1], 1);
  ASSERT_TRUE(parser.NextReply(&out));
  EXPECT_EQ(out.encoder, reply.encoder);
  EXPECT_EQ(parser.pending(), 0u);
  EXPECT_EQ(parser.malformed(), 0u);
}

TEST(FalconProtocol, ParserResyncsOnTruncatedCorruptAndNoisyFrames) {
  ReplyFrame a, b, c;
  a.encoder = {1, 2, 3};
  b.encoder = {4, 5, 6};
  c.encoder = {7, 8, 9};
  const Frame fa = EncodeReply(a), fb = EncodeReply(b), fc = EncodeReply(c);
  Frame corrupt = EncodeReply(ReplyFrame{});
  corrupt[5] = 'Z';
  std::vector<uint8_t> stream = {'x', '>', 0x00};  // noise before anything
  stream.insert(stream.end(), fa.begin(), fa.begin() + 7);  // truncated frame
  stream.insert(stream.end(), fb.begin(), fb.end());
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), {'<', 'C', 0xFF});  // a stray '<'
  stream.insert(stream.end(), fc.begin(), fc.end());

  FrameParser parser(FrameParser::Direction::kFromDevice);
  parser.Append(stream);
  std::vector<ReplyFrame> got;
  ReplyFrame out;
  while (parser.NextReply(&out)) got.push_back(out);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].encoder, b.encoder);
  EXPECT_EQ(got[1].encoder, c.encoder);
  EXPECT_EQ(parser.malformed(), 3u);  // the truncated, the corrupt and the stray '<'
  EXPECT_EQ(parser.skipped_bytes(), 3u + 7u - 1u + 15u + 2u);
  EXPECT_EQ(parser.frames(), 2u);
  EXPECT_EQ(parser.pending(), 0u);
}

TEST(FalconProtocol, ParserSurvivesRandomGarbage) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(0, 255);
  FrameParser parser(FrameParser::Direction::kFromDevice);
  const Frame good = EncodeReply(ReplyFrame{});
  size_t good_sent = 0, good_got = 0;
  for (int round = 0; round < 500; ++round) {
    std::vector<uint8_t> chunk(static_cast<size_t>(byte(rng) % 40));
    for (auto& b : chunk) b = static_cast<uint8_t>(byte(rng));
    parser.Append(chunk);
    ReplyFrame out;
    while (parser.NextReply(&out)) ++good_got;
    if (round % 5 == 0) {
      parser.Append(good.data(), good.size());
      ++good_sent;
      while (parser.NextReply(&out)) ++good_got;
    }
    EXPECT_LT(parser.pending(), kFrameSize);
  }
  // a stray '<' before a good frame costs one malformed window, never the good frame
  EXPECT_EQ(good_got, good_sent);
}

TEST(FalconProtocol, CommandParserForTheDeviceSide) {
  CommandFrame command;
  command.motor = {-100, 200, -300};
  command.flags = kFlagHoming;
  const Frame frame = EncodeCommand(command);
  FrameParser parser(FrameParser::Direction::kToDevice);
  parser.Append(frame.data(), 10);
  CommandFrame out;
  EXPECT_FALSE(parser.NextCommand(&out));
  parser.Append(frame.data() + 10, 6);
  ASSERT_TRUE(parser.NextCommand(&out));
  EXPECT_EQ(out.motor, command.motor);
  EXPECT_EQ(out.flags, kFlagHoming);
}

}  // namespace
}  // namespace haptics::falcon
