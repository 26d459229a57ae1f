// XML text: the four characters that end text or a quoted attribute written as entities.
#include "stratagem/core/xml_text.h"

#include <gtest/gtest.h>

namespace stratagem {
namespace {

TEST(XmlTextTest, WritesMarkupCharactersAsEntities) {
  EXPECT_EQ(xmlEscaped("link:a"), "link:a");
  EXPECT_EQ(xmlEscaped("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  EXPECT_EQ(xmlEscaped(""), "");
}

}  // namespace
}  // namespace stratagem
