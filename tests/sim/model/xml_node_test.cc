#include "sim/model/xml_node.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace gv2r::sim {
namespace {

TEST(XmlNode, NumbersRoundTripExactly) {
  for (const double v : {0.1, -1.5707963267948966, 1e-7, 123456.789, 0.0, -0.0, 2.0 / 3.0})
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v);
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(0.25), "0.25");
  EXPECT_EQ(format_numbers({1, 2.5, -3}), "1 2.5 -3");
}

TEST(XmlNode, WritesNestedElementsWithEscapedAttributes) {
  XmlNode root("mujoco");
  root.add("geom").set("name", "a<b&\"c\"").set("size", std::vector<double>{0.1, 0.2});
  root.set("model", "m").set("model", "n");  // replaced, not duplicated
  EXPECT_EQ(root.attribute("model"), "n");
  EXPECT_EQ(root.to_string(),
            "<mujoco model=\"n\">\n  <geom name=\"a&lt;b&amp;&quot;c&quot;\" size=\"0.1 0.2\"/>\n"
            "</mujoco>\n");
}

}  // namespace
}  // namespace gv2r::sim
