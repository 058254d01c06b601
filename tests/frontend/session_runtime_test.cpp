// The runtime both front-ends share (src/frontend/): the bounded inbox keeps order and refuses
// past its capacity; the session thread's loop applies what arrived before it renders, and
// hands on a picture that shows it; the thread keeps what the session threw for the front-end.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "frontend/inbox.h"
#include "frontend/latest_slot.h"
#include "frontend/session_loop.h"
#include "frontend/session_thread.h"
#include "scene/scene_error.h"

namespace {

using namespace ambient;

viewer::SessionOptions smallSession(const std::string& scene) {
  viewer::SessionOptions o;
  o.scene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/" + scene;
  o.width = 160;
  o.height = 90;
  o.playing = false;
  return o;
}

TEST(FrontendInbox, KeepsTheOrderAndRefusesPastItsCapacity) {
  frontend::Inbox<int> inbox(3);
  EXPECT_TRUE(inbox.push(1));
  EXPECT_TRUE(inbox.push(2));
  EXPECT_TRUE(inbox.push(3));
  EXPECT_FALSE(inbox.push(4));  // the newest is dropped
  EXPECT_EQ(inbox.drain(), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(inbox.drain().empty());
  EXPECT_TRUE(inbox.push(5));  // room again
  EXPECT_EQ(inbox.drain(), (std::vector<int>{5}));
}

TEST(FrontendLoop, AResizeThatArrivedIsAppliedBeforeThePictureHandedOn) {
  frontend::Inbox<viewer::InputEvent> inbox;
  frontend::LatestSlot<image::Image> pictures;
  std::atomic<bool> stop{false};
  std::atomic<int> applied{0};
  frontend::LoopHooks<viewer::InputEvent> hooks;
  hooks.apply = [&](viewer::Session& s, viewer::InputEvent& e) {
    s.handle(e);
    ++applied;
  };
  hooks.present = [&](viewer::Session&, const image::Image& img) { pictures.put(img); };
  ASSERT_TRUE(inbox.push(viewer::Resize{200, 120, 1}));
  frontend::SessionThread thread(smallSession("beanie_passive.toml"),
                                 [&](viewer::Session& s) { frontend::runLoop(s, inbox, stop, 60, hooks); });
  // the first picture is at the size the resize asked for, not the options' 160 x 90
  std::optional<image::Image> first;
  for (int i = 0; i < 600 && !first && !thread.ended(); ++i) first = pictures.wait(std::chrono::milliseconds(100));
  stop = true;
  thread.join();
  ASSERT_FALSE(thread.error()) << "the session thread threw";
  ASSERT_TRUE(first) << "no picture was handed on";
  EXPECT_EQ(first->width, 200);
  EXPECT_EQ(first->height, 120);
  EXPECT_EQ(first->rgba.size(), size_t(200) * 120 * 4);
  EXPECT_EQ(applied.load(), 1);
  EXPECT_TRUE(thread.ready());
}

TEST(FrontendThread, KeepsWhatTheSessionThrewForTheFrontEnd) {
  std::exception_ptr seen;
  bool body_ran = false;
  frontend::SessionThread thread(
      smallSession("no_such_scene.toml"), [&](viewer::Session&) { body_ran = true; },
      [&](std::exception_ptr e) { seen = e; });
  thread.join();
  EXPECT_FALSE(thread.ready());
  EXPECT_TRUE(thread.ended());
  EXPECT_FALSE(body_ran);
  ASSERT_TRUE(thread.error());
  EXPECT_EQ(seen, thread.error());
  EXPECT_THROW(std::rethrow_exception(thread.error()), scene::SceneError);
}

}  // namespace
