/*---------------------------------------------------------------------------*\
  Unit tests of the run's clock (solver/core/TimeControl.H): write and end
  times hit (to rounding: the last step is the remainder), the remainder of
  an adjustable step split in two instead of a sliver, the first step capped
  by deltaT, timeStep writes counted from the start step.
\*---------------------------------------------------------------------------*/
#include "TimeControl.H"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sph;

namespace
{

ControlDict parse(const std::string& text)
{
    return ControlDict::fromDictionary(Dictionary::parse(text, "system/controlDict"));
}

struct Stepping
{
    std::vector<double> steps, writes;
};

//- Step from t0 with a stable step `stable` until the end
Stepping run(const ControlDict& c, double t0, std::int64_t step0, double stable)
{
    TimeControl time(c, t0, step0);
    Stepping r;
    double t = t0;
    std::int64_t step = step0;
    while (time.running(t) && r.steps.size() < 10000)
    {
        const double dt = time.deltaT(t, step, [&](double maxCo) { return maxCo / 0.3 * stable; });
        t += dt;
        ++step;
        r.steps.push_back(dt);
        if (time.writeNow(t, step) || time.atEnd(t)) r.writes.push_back(t);
    }
    return r;
}

} // namespace

TEST(TimeControl, AdjustableRunTimeHitsWriteAndEndTimes)
{
    const ControlDict c = parse("endTime 0.35; deltaT 0.03; adjustTimeStep yes; maxCo 0.3; "
                                "writeControl adjustableRunTime; writeInterval 0.1; writeTimes (0.25);");
    const Stepping r = run(c, 0.0, 0, 0.03);
    const std::vector<double> expected = {0.1, 0.2, 0.25, 0.3, 0.35};
    ASSERT_EQ(r.writes.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(r.writes[k], expected[k], 1e-12) << k;
    // no step longer than the stable one, none shorter than a third of it
    // (a remainder between one and two steps is split into two halves)
    for (double dt : r.steps)
    {
        EXPECT_LE(dt, 0.03 * (1 + 1e-12));
        EXPECT_GT(dt, 0.03 / 3);
    }
}

TEST(TimeControl, FirstAdjustableStepIsAtMostDeltaT)
{
    const ControlDict c = parse("endTime 1; deltaT 0.001; adjustTimeStep yes; maxCo 0.3; writeInterval 0.5;");
    const Stepping r = run(c, 0.0, 0, 0.05);
    ASSERT_GT(r.steps.size(), 2u);
    EXPECT_DOUBLE_EQ(r.steps[0], 0.001);
    EXPECT_DOUBLE_EQ(r.steps[1], 0.05);
    const Stepping restart = run(c, 0.2, 7, 0.05);   // a restarted run takes the stable step at once
    EXPECT_DOUBLE_EQ(restart.steps[0], 0.05);
}

TEST(TimeControl, MaxDeltaTCapsTheStableStep)
{
    const ControlDict c = parse("endTime 1; deltaT 0.01; adjustTimeStep yes; maxCo 0.3; maxDeltaT 0.02; "
                                "writeInterval 0.5;");
    const Stepping r = run(c, 0.0, 3, 0.05);
    EXPECT_DOUBLE_EQ(r.steps[0], 0.02);
}

TEST(TimeControl, TimeStepWritesCountFromTheStartStep)
{
    const ControlDict c = parse("endTime 0.1; deltaT 0.01; adjustTimeStep no; "
                                "writeControl timeStep; writeInterval 4;");
    // restarted at step 3, t = 0.03: a write 4 steps later (step 7), the next
    // would be at step 11, after the end (step 10), which is written
    const Stepping r = run(c, 0.03, 3, 1.0);
    ASSERT_EQ(r.writes.size(), 2u);
    EXPECT_NEAR(r.writes[0], 0.07, 1e-12);
    EXPECT_NEAR(r.writes[1], 0.1, 1e-12);
    EXPECT_EQ(r.steps.size(), 7u);
    for (double dt : r.steps) EXPECT_NEAR(dt, 0.01, 1e-12);   // the last: the remainder
}

TEST(TimeControl, RunTimeRestartOffTheGridWritesOnTheGrid)
{
    const ControlDict c = parse("endTime 0.5; deltaT 0.01; adjustTimeStep no; "
                                "writeControl adjustableRunTime; writeInterval 0.2;");
    // from 0.13: 0.2 and 0.4 (startTime + k writeInterval), then the end
    const Stepping r = run(c, 0.13, 13, 1.0);
    ASSERT_EQ(r.writes.size(), 3u);
    EXPECT_NEAR(r.writes[0], 0.2, 1e-12);
    EXPECT_NEAR(r.writes[1], 0.4, 1e-12);
    EXPECT_NEAR(r.writes[2], 0.5, 1e-12);
}
