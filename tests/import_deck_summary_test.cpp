// app/import_deck_command.cpp: what `atb import-deck` prints at its end: the counts of what it
// wrote (a count of one in the singular), what it left unconverted (each item after the colon),
// and that it replaced an earlier import of the same deck.

#include <gtest/gtest.h>

#include <string>

#include "atb_test_paths.h"
#include "support/atb_process.h"
#include "support/temp_folder.h"

namespace atb {
namespace {

using testing::CommandResult;
using testing::contains;
using testing::runAtb;

const std::string kLat2g = std::string(ATB_SOURCE_DIR) + "/experiments/atb_decks/lat2g.lin";

TEST(ImportDeckSummary, CountsUnconvertedItemsAndAReplacedImport) {
    const testing::TempFolder folder;
    const CommandResult first = runAtb({"import-deck", kLat2g, "-o", folder.path("out")});
    ASSERT_EQ(first.exit_code, 0) << first.err;
    EXPECT_TRUE(contains(first.out, ", 1 belt, 0 muscles, ")) << first.out;
    EXPECT_TRUE(contains(first.out, "1 not converted:\n  - E functions left out")) << first.out;
    EXPECT_FALSE(contains(first.out, "replaced")) << first.out;
    const CommandResult second = runAtb({"import-deck", kLat2g, "-o", folder.path("out")});
    ASSERT_EQ(second.exit_code, 0) << second.err;
    EXPECT_TRUE(contains(
        second.out, "(this replaced the earlier import " + folder.path("out/lat2g.yaml") + ")"))
        << second.out;
}

}  // namespace
}  // namespace atb
