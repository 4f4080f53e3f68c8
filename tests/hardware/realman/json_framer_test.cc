#include "hardware/realman/json_framer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gv2r::hw::realman {
namespace {

std::vector<std::string> drain(JsonFramer& framer) {
  std::vector<std::string> objects;
  while (auto object = framer.next()) objects.push_back(*object);
  return objects;
}

TEST(JsonFramer, SeveralObjectsInOneRead) {
  JsonFramer framer;
  framer.feed(
      "{\"command\":\"movej\",\"receive_state\":true}\r\n"
      "{\"state\":\"current_trajectory_state\",\"trajectory_state\":true,\"device\":0}\r\n");
  const auto objects = drain(framer);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0], "{\"command\":\"movej\",\"receive_state\":true}");
  EXPECT_EQ(objects[1],
            "{\"state\":\"current_trajectory_state\",\"trajectory_state\":true,\"device\":0}");
  EXPECT_EQ(framer.buffered(), 0u);
}

TEST(JsonFramer, ObjectSplitByteByByte) {
  const std::string text =
      "{\"state\":\"current_arm_state\",\"arm_state\":{\"joint\":[1,2,3],\"arm_err\":0}}\r\n";
  JsonFramer framer;
  std::vector<std::string> objects;
  for (char c : text) {
    framer.feed(std::string(1, c));
    for (auto& o : drain(framer)) objects.push_back(o);
  }
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], text.substr(0, text.size() - 2));
}

TEST(JsonFramer, BracesAndEscapedQuotesInsideStringsDoNotEndTheObject) {
  JsonFramer framer;
  framer.feed("{\"note\":\"a } and a \\\" and { [\",\"x\":1}{\"y\":2}");
  const auto objects = drain(framer);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0], "{\"note\":\"a } and a \\\" and { [\",\"x\":1}");
  EXPECT_EQ(objects[1], "{\"y\":2}");
}

TEST(JsonFramer, IncompleteObjectWaitsForMoreBytes) {
  JsonFramer framer;
  framer.feed("{\"state\":\"joint_state\",\"joint\":[1,2");
  EXPECT_FALSE(framer.next().has_value());
  framer.feed(",3]}");
  const auto object = framer.next();
  ASSERT_TRUE(object.has_value());
  EXPECT_EQ(*object, "{\"state\":\"joint_state\",\"joint\":[1,2,3]}");
}

TEST(JsonFramer, BytesOutsideAnObjectAreAFramingError) {
  JsonFramer framer;
  framer.feed("garbage{\"a\":1}");
  EXPECT_THROW(framer.next(), FramingError);
  // The framer resynchronises on later data.
  framer.feed("{\"b\":2}");
  const auto object = framer.next();
  ASSERT_TRUE(object.has_value());
  EXPECT_EQ(*object, "{\"b\":2}");
}

TEST(JsonFramer, OversizedIncompleteObjectIsAFramingError) {
  JsonFramer framer(64);
  framer.feed("{\"joint\":[" + std::string(100, '1'));
  EXPECT_THROW(framer.next(), FramingError);
}

}  // namespace
}  // namespace gv2r::hw::realman
