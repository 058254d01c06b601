// The page's messages (src/web/messages.h): each type parses to the event it names; anything
// malformed, out of range, oversized or unknown is refused with a reason, never thrown; and
// the fuzz seeds and regressions go through the fuzz target's body.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_inputs.h"
#include "fuzz/serve_messages_input.h"
#include "web/messages.h"

using namespace ambient;
using web::parseMessage;

namespace {

template <class T>
T eventOf(const std::string& text) {
  const web::Message m = parseMessage(text);
  const auto* e = std::get_if<viewer::InputEvent>(&m);
  EXPECT_NE(e, nullptr) << text << ": " << (std::holds_alternative<web::Refused>(m) ? std::get<web::Refused>(m).reason : "");
  if (!e || !std::holds_alternative<T>(*e)) return T{};
  return std::get<T>(*e);
}

std::string refusal(const std::string& text) {
  const web::Message m = parseMessage(text);
  const auto* r = std::get_if<web::Refused>(&m);
  return r ? r->reason : "";
}

}  // namespace

TEST(ServeMessages, EachTypeGivesItsEvent) {
  const auto move = eventOf<viewer::MouseMove>("m 640.5 -3");
  EXPECT_FLOAT_EQ(move.x, 640.5f);
  EXPECT_FLOAT_EQ(move.y, -3.0f);
  const auto button = eventOf<viewer::MouseButton>("b 2 1");
  EXPECT_EQ(button.button, 2);
  EXPECT_TRUE(button.down);
  EXPECT_FLOAT_EQ(eventOf<viewer::Wheel>("w 0 -1.5").dy, -1.5f);
  const auto key = eventOf<viewer::KeyEvent>("k PageDown 0");
  EXPECT_EQ(key.key, viewer::Key::PageDown);
  EXPECT_FALSE(key.down);
  const auto mods = eventOf<viewer::Modifiers>("o 1 0 1 0");
  EXPECT_TRUE(mods.ctrl && mods.alt && !mods.shift && !mods.super);
  EXPECT_EQ(eventOf<viewer::TextInput>("t 969").codepoint, 969u);  // ω
  const auto size = eventOf<viewer::Resize>("r 1920 1080 1.5");
  EXPECT_EQ(size.width, 1920);
  EXPECT_EQ(size.height, 1080);
  EXPECT_FLOAT_EQ(size.ui_scale, 1.5f);
}

TEST(ServeMessages, EditsKeepTheirValueAndPingsTheirId) {
  const web::Message e = parseMessage("e view.camera \"fit or not\"");
  ASSERT_TRUE(std::holds_alternative<web::EditMessage>(e));
  EXPECT_EQ(std::get<web::EditMessage>(e).key, "view.camera");
  EXPECT_EQ(std::get<web::EditMessage>(e).value, "\"fit or not\"");
  const web::Message p = parseMessage("p 4294967295");
  ASSERT_TRUE(std::holds_alternative<web::PingMessage>(p));
  EXPECT_EQ(std::get<web::PingMessage>(p).id, 4294967295u);
}

TEST(ServeMessages, CodecsAreJpegOrH264Exactly) {
  const web::Message h = parseMessage("c h264");
  ASSERT_TRUE(std::holds_alternative<web::CodecMessage>(h));
  EXPECT_EQ(std::get<web::CodecMessage>(h).codec, web::Codec::H264);
  const web::Message j = parseMessage("c jpeg");
  ASSERT_TRUE(std::holds_alternative<web::CodecMessage>(j));
  EXPECT_EQ(std::get<web::CodecMessage>(j).codec, web::Codec::Jpeg);
  for (const char* bad : {"c", "c ", "c H264", "c h265", "c jpeg ", "c jpeg 1", "c vp9", "c auto"})
    EXPECT_NE(refusal(bad), "") << "accepted: '" << bad << "'";
  EXPECT_EQ(refusal("c h265"), "unknown codec");
  EXPECT_EQ(refusal("c jpeg 1"), "expected 1 fields");
}

TEST(ServeMessages, EveryKeyNameRoundTrips) {
  for (int i = 0; i < static_cast<int>(viewer::Key::Count); ++i) {
    const auto k = static_cast<viewer::Key>(i);
    EXPECT_EQ(web::keyByName(web::keyName(k)), k) << web::keyName(k);
    EXPECT_EQ(eventOf<viewer::KeyEvent>(std::string("k ") + web::keyName(k) + " 1").key, k);
  }
  EXPECT_EQ(web::keyByName("space"), viewer::Key::Count);  // names are exact
}

TEST(ServeMessages, MalformedMessagesAreRefusedWithAReason) {
  for (const char* bad : {"", "m", "m ", "m 1", "m 1 2 3", "m 1  2", "m x 2", "m 1e6 0", "m nan 0", "m inf 0",
                          "b 3 1", "b 0 2", "b -1 0", "w 0 101", "k space 1", "k Space", "k Space yes",
                          "o 1 0 0", "o 1 0 0 2", "t 31", "t 55296", "t 1114112", "t 127", "r 15 720 1",
                          "r 1280 4097 1", "r 1280 720 0.1", "r 1280 720 9", "p -1", "p 4294967296", "e", "e key",
                          "e bad/key 1", "e k\x01y 1", "e key \x1b[2J", "z 1 2", "mm 1 2", "\xff\xfe", "m 1 2\n"}) {
    EXPECT_NE(refusal(bad), "") << "accepted: '" << bad << "'";
  }
  EXPECT_EQ(refusal("q 1"), "unknown type");
}

TEST(ServeMessages, OversizedMessagesAreRefused) {
  std::string big = "e beanie.1.phi " + std::string(web::kMaxMessageBytes, '1');
  EXPECT_NE(refusal(big).find("bytes"), std::string::npos);
  // an edit's value is bounded too, below the message limit
  EXPECT_EQ(refusal("e beanie.1.phi " + std::string(1024, '1')), "");
  EXPECT_EQ(refusal("e beanie.1.phi " + std::string(1025, '1')), "bad value");
}

TEST(ServeMessages, FuzzSeedsAndRegressionsParseWithinBounds) {
  int accepted = 0, files = 0;
  for (const auto& f : ambient::fuzz::inputsOf("serve_messages")) {
    const std::string bytes = ambient::fuzz::bytesOf(f);
    ambient::fuzz::parseServeMessage(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++files;
    if (!std::holds_alternative<web::Refused>(parseMessage(bytes))) ++accepted;
  }
  ASSERT_GE(files, 10) << "the committed serve_messages seeds are missing";
  EXPECT_GE(accepted, 10) << "the seeds should be valid messages, one of each type";
}
