// The registries hand out entries that stay whole: a replacement is a new entry, so a reference
// taken before it (by a sweep's worker, a session) still reads the old one, and readers on other
// threads never see an entry half overwritten.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

#include "scene/named_registry.h"
#include "study/system.h"

namespace ambient {
namespace {

TEST(NamedRegistry, AReplacementLeavesAnEarlierReferenceWhole) {
  scene::NamedRegistry<std::string> r;
  const std::string& first = r.add("a", "first value");
  r.add("b", "other");
  r.add("a", "second value");
  EXPECT_EQ(first, "first value");
  ASSERT_NE(r.find("a"), nullptr);
  EXPECT_EQ(*r.find("a"), "second value");
  // the replacement keeps its place in the order
  ASSERT_EQ(r.all().size(), 2u);
  EXPECT_EQ(*r.all()[0], "second value");
  EXPECT_EQ(r.find("c"), nullptr);
}

TEST(NamedRegistry, ReadersOnOtherThreadsSeeOnlyWholeEntries) {
  // each entry is a string of one repeated letter: a torn entry would mix two letters
  scene::NamedRegistry<std::string> r;
  r.add("x", std::string(4096, 'a'));
  std::atomic<bool> torn = false, done = false;
  std::thread reader([&] {
    while (!done)
      if (const std::string* s = r.find("x"))
        if (s->find_first_not_of(s->front()) != std::string::npos) torn = true;
  });
  for (int i = 0; i < 2000; ++i) r.add("x", std::string(4096 + i % 7, char('a' + i % 26)));
  done = true;
  reader.join();
  EXPECT_FALSE(torn);
}

TEST(SystemRegistry, AnEntryHandedOutSurvivesItsReplacement) {
  scene::SceneSpec spec;
  spec.system = "registry_test_system";
  study::SystemEntry e;
  e.sections.name = spec.system;
  e.plot_column = "first";
  study::registerSystem(e);
  const study::SystemEntry& held = study::systemOf(spec);
  e.plot_column = "second";
  study::registerSystem(e);
  EXPECT_EQ(held.plot_column, "first");
  EXPECT_EQ(study::systemOf(spec).plot_column, "second");
}

}  // namespace
}  // namespace ambient
