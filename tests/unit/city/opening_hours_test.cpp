#include "city/opening_hours.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

TEST(OpeningHours, WeekdaysAndOffDays) {
  std::string error;
  const auto h = parseOpeningHours("Mo-Sa 09:00-20:00; Su off", &error);
  ASSERT_TRUE(h) << error;
  EXPECT_TRUE(h->isOpen(0, 9.0));
  EXPECT_TRUE(h->isOpen(5, 19.99));
  EXPECT_FALSE(h->isOpen(5, 20.0));  // closing time is exclusive
  EXPECT_FALSE(h->isOpen(2, 8.5));
  EXPECT_FALSE(h->isOpen(6, 12.0));
}

TEST(OpeningHours, SplitSpansListsAndCommaRules) {
  const auto h = parseOpeningHours("Mo,We,Fr 08:00-12:30,14:00-18:00, Sa 10:00-14:00");
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->isOpen(0, 12.0));
  EXPECT_FALSE(h->isOpen(0, 13.0));
  EXPECT_TRUE(h->isOpen(4, 17.5));
  EXPECT_FALSE(h->isOpen(1, 10.0));  // Tuesday not named
  EXPECT_TRUE(h->isOpen(5, 13.0));
  EXPECT_FALSE(h->isOpen(5, 15.0));
}

TEST(OpeningHours, PastMidnightAndWrappingDays) {
  const auto bar = parseOpeningHours("Fr-Sa 18:00-02:00");
  ASSERT_TRUE(bar);
  EXPECT_TRUE(bar->isOpen(4, 23.0));
  EXPECT_TRUE(bar->isOpen(5, 1.5));   // Friday's night goes on into Saturday
  EXPECT_TRUE(bar->isOpen(6, 1.5));   // and Saturday's into Sunday
  EXPECT_FALSE(bar->isOpen(0, 1.5));  // Sunday night closed
  const auto late = parseOpeningHours("Su-Mo 22:00-26:00");
  ASSERT_TRUE(late);
  EXPECT_TRUE(late->isOpen(0, 1.0));
  EXPECT_TRUE(late->isOpen(1, 1.0));
  EXPECT_FALSE(late->isOpen(2, 1.0));
}

TEST(OpeningHours, LaterRulesReplaceDaysAndAllDayForms) {
  const auto h = parseOpeningHours("09:00-18:00; Sa 10:00-13:00; Su closed");
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->isOpen(3, 17.0));
  EXPECT_FALSE(h->isOpen(5, 17.0));
  EXPECT_TRUE(h->isOpen(5, 12.0));
  EXPECT_FALSE(h->isOpen(6, 12.0));
  const auto always = parseOpeningHours(" 24/7 ");
  ASSERT_TRUE(always);
  EXPECT_EQ(*always, alwaysOpen());
  for (int d = 0; d < 7; ++d) EXPECT_TRUE(always->isOpen(d, 3.0));
}

TEST(OpeningHours, BadInputIsRejectedWithAColumn) {
  for (const char* bad : {"", "sunrise-sunset", "Mo-Fr 9-17", "Mo-Fr 09:00", "Mo-Fr 25:00-26:00",
                          "Jan-Mar Mo 10:00-12:00",
                          "Mo 08:00-09:00,10:00-11:00,12:00-13:00,14:00-15:00,16:00-17:00",
                          "Mo-Fr 09:61-10:00", "Mo-Fr 10:00+", ";;;", "Xx 10:00-12:00"}) {
    std::string error;
    EXPECT_FALSE(parseOpeningHours(bad, &error)) << bad;
    EXPECT_NE(error.find("column"), std::string::npos) << bad << ": " << error;
  }
}

TEST(OpeningHours, HolidayRulesAreSkipped) {
  const auto h = parseOpeningHours("Mo-Sa 10:00-20:00; PH off; SH Mo-Fr 10:00-12:00");
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->isOpen(2, 15.0));
  EXPECT_FALSE(h->isOpen(6, 15.0));
}

// The forms most of Aachen's shops are tagged with: holidays inside a day list, comments in
// place of times, fallback rules.
TEST(OpeningHours, HolidaysInDayListsCommentsAndFallbacks) {
  const auto sunday_off = parseOpeningHours("Mo-Fr 10:00-19:00; Sa 10:00-18:00; Su,PH off");
  ASSERT_TRUE(sunday_off);
  EXPECT_TRUE(sunday_off->isOpen(5, 17.5));
  EXPECT_FALSE(sunday_off->isOpen(6, 12.0));
  const auto holidays_first = parseOpeningHours("Mo-Sa 09:00-20:00; PH,Su off");
  ASSERT_TRUE(holidays_first);
  EXPECT_FALSE(holidays_first->isOpen(6, 12.0));
  EXPECT_TRUE(holidays_first->isOpen(2, 12.0));
  const auto by_appointment = parseOpeningHours(R"(Mo-Fr 08:00-18:00; Sa "nach Vereinbarung"; Su,PH off)");
  ASSERT_TRUE(by_appointment);
  EXPECT_FALSE(by_appointment->isOpen(5, 12.0));
  EXPECT_TRUE(by_appointment->isOpen(4, 12.0));
  const auto fallback = parseOpeningHours(R"(Mo-Fr 10:00-18:30; Sa 10:00-14:00 || "und auf Vereinbarung")");
  ASSERT_TRUE(fallback);
  EXPECT_TRUE(fallback->isOpen(5, 13.0));
  EXPECT_FALSE(fallback->isOpen(5, 15.0));
  const auto remark = parseOpeningHours(R"(Mo-Fr 09:00-18:00 "by appointment")");  // a remark on the rule
  ASSERT_TRUE(remark);
  EXPECT_TRUE(remark->isOpen(0, 10.0));
  EXPECT_FALSE(parseOpeningHours("Mar 15-Oct 31 Mo-Th 07:00-17:00"));
}

TEST(OpeningHours, DefaultShopHours) {
  const OpeningHours h = defaultShopHours();
  EXPECT_TRUE(h.isOpen(6, 21.9));
  EXPECT_FALSE(h.isOpen(6, 22.0));
  EXPECT_FALSE(h.isOpen(0, 7.0));
}

}  // namespace
}  // namespace polis
