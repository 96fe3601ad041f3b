// lineaSweep flag errors: each case answered with its own sentence naming the flag, the host mesh unchanged.
#include "stand_in_scene.h"

namespace maya_style_test {
namespace {

struct BadFlags {
  const char* line;
  const char* error;  // the one line the host displays, after "lineaSweep: "
};

void PrintTo(const BadFlags& bad, std::ostream* os) { *os << bad.line; }

class BadFlagsTest : public StandInMayaTest, public ::testing::WithParamInterface<BadFlags> {};

TEST_P(BadFlagsTest, IsRefusedWithItsOwnErrorAndChangesNothing) {
  select_path(kRow3);
  const HostMesh before = plane();
  const MStatus status = maya.executeCommand(GetParam().line);
  EXPECT_FALSE(status);
  ASSERT_EQ(maya.errors().size(), 1u) << error_text();
  EXPECT_EQ(maya.errors()[0], std::string("lineaSweep: ") + GetParam().error);
  EXPECT_EQ(status.errorString(), GetParam().error);
  expect_identical(plane(), before);
  EXPECT_EQ(maya.undoQueueLength(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    StandInMayaTest, BadFlagsTest,
    ::testing::Values(
        BadFlags{"lineaSweep -colour red", "-colour: not a flag of this command"},
        BadFlags{"lineaSweep -k", "-k/-scale: needs 1 value, but none was given"},
        BadFlags{"lineaSweep -k -alpha 2", "-k/-scale: needs 1 value, but none was given"},
        BadFlags{"lineaSweep -step 0 1", "-st/-step: needs 3 values, but 2 values were given"},
        BadFlags{"lineaSweep -k abc", "-k/-scale: 'abc' is not a number"},
        BadFlags{"lineaSweep -k 1e999", "-k/-scale: '1e999' is not a number"},
        BadFlags{"lineaSweep -level 1.5", "-l/-level: '1.5' is not an integer"},
        BadFlags{"lineaSweep -closed maybe", "-cl/-closed: 'maybe' is not on/off, true/false, yes/no or 1/0"},
        BadFlags{"lineaSweep -k 1 -scale 2", "-k/-scale: given more than once; it takes one set of values"},
        BadFlags{"lineaSweep -type ribb",
                 "-t/-type: 'ribb' is not one of rib, groove, bump, cavity, boss or pocket"},
        BadFlags{"lineaSweep -behaviour linear",
                 "-b/-behaviour: 'linear' is not one of constant, monotone or mixed"},
        BadFlags{"lineaSweep -k 1 -k0 0.5 -k1 1",
                 "-k/-scale: conflicts with -k0/-scaleStart (a monotone scale), which uses -k0 and -k1"},
        BadFlags{"lineaSweep -behaviour constant -k0 1",
                 "-k0/-scaleStart: conflicts with -behaviour constant, which uses -k"},
        BadFlags{"lineaSweep -k 2 -portion 0:constant:1",
                 "-k/-scale: conflicts with -p/-portion (a mixed scale), which uses -portion"},
        BadFlags{"lineaSweep -k0 0.5", "-k1/-scaleEnd: a monotone scale needs both -k0 and -k1"},
        BadFlags{"lineaSweep -behaviour mixed", "-p/-portion: a mixed scale needs at least one -portion"},
        BadFlags{"lineaSweep -portion 0:linear:1",
                 "-p/-portion (use 1): 'linear' in '0:linear:1' is not constant or monotone"},
        BadFlags{"lineaSweep -portion 0:constant:1 -portion 3:monotone:1",
                 "-p/-portion (use 2): '3:monotone:1': a monotone portion has two factors; write "
                 "START:constant:K or START:monotone:K0:K1"},
        BadFlags{"lineaSweep -portion x:constant:1",
                 "-p/-portion (use 1): 'x' in 'x:constant:1' is not a start position (an integer)"},
        BadFlags{"lineaSweep -portion 0:monotone:1:y", "-p/-portion (use 1): 'y' in '0:monotone:1:y' is not a number"},
        BadFlags{"lineaSweep -step 0 1 0", "-st/-step: only used with -pat/-pattern"},
        BadFlags{"lineaSweep -pattern spiral 3", "-pat/-pattern: 'spiral' is not one of translation or rotation"},
        BadFlags{"lineaSweep -pattern translation three", "-pat/-pattern: 'three' is not an integer"},
        BadFlags{"lineaSweep -pattern translation 0 -step 0 1 0",
                 "-pat/-pattern: 0 copies; a pattern has 1 or more"},
        BadFlags{"lineaSweep -pattern translation 3", "-st/-step: -pattern translation needs -step x y z"},
        BadFlags{"lineaSweep -pattern translation 3 -step 0 1 0 -angle 30",
                 "-ang/-angle: conflicts with -pattern translation, which uses -step"},
        BadFlags{"lineaSweep -pattern rotation 3 -step 0 1 0",
                 "-st/-step: conflicts with -pattern rotation, which uses -angle"},
        BadFlags{"lineaSweep -pattern rotation 3", "-ang/-angle: -pattern rotation needs -angle (degrees)"}));

TEST_F(StandInMayaTest, NegativeNumbersAreValuesNotFlags) {
  select_path(kRow3);
  // -k -1 reaches Linea, which refuses the factor (and names the flag).
  EXPECT_FALSE(maya.executeCommand("lineaSweep -k -1"));
  EXPECT_NE(error_text().find("k (flag -k/-scale): "), std::string::npos) << error_text();
  EXPECT_NE(error_text().find("[negative_scale]"), std::string::npos) << error_text();
}

TEST_F(StandInMayaTest, AnUnclosedQuoteIsTheHostsError) {
  EXPECT_FALSE(maya.executeCommand("lineaSweep \"-type rib"));
  EXPECT_EQ(error_text(), "a quote is not closed: lineaSweep \"-type rib\n");
}

TEST_F(StandInMayaTest, AnUnknownCommandIsTheHostsError) {
  EXPECT_FALSE(maya.executeCommand("lineaSwep -type rib"));
  EXPECT_EQ(error_text(), "Cannot find procedure \"lineaSwep\".\n");
}

}  // namespace
}  // namespace maya_style_test
