#include "firmware/learner/learner_console.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <string>

#include "firmware/learner/config_keys.hpp"
#include "tests/firmware/learner/learner_rig.hpp"

namespace mitpar::firmware::learner {
namespace {

namespace lrn = mitpar::learner;
using fixture::Rig;
using fixture::TestTable;
using ::testing::HasSubstr;
using ::testing::Not;

// A terminal whose transmit queue holds kCapacity characters and empties only when the
// console services it, as a slow line does: a long reply has to come out in pieces.
class FakeConsole final : public hal::Console {
  public:
    static constexpr std::size_t kCapacity = 600;

    void write(const char* text, std::size_t length) override {
        const std::size_t taken = std::min(length, room());
        queued.append(text, taken);
        lost += static_cast<std::uint32_t>(length - taken);
    }
    std::size_t room() const override { return kCapacity - queued.size(); }
    void service() override {
        output += queued;
        queued.clear();
    }
    std::uint32_t dropped() const override { return lost; }
    bool drained() const override { return queued.empty(); }
    bool read_char(char& c) override {
        if (input.empty()) {
            return false;
        }
        c = input.front();
        input.pop_front();
        return true;
    }
    std::deque<char> input;
    std::string queued;
    std::string output;
    std::uint32_t lost = 0;
};

struct Terminal {
    Terminal() {
        console.begin();
        fake.service();
    }

    // Types a line and returns everything the board answered to it, polling as the
    // background does until the input is read and the reply is out.
    std::string type(const std::string& line, const char* end = "\n") {
        fake.output.clear();
        for (char c : line + end) {
            fake.input.push_back(c);
        }
        for (polls = 0;
             polls < 100000 && (!fake.input.empty() || console.replying() || !fake.queued.empty());
             ++polls) {
            console.poll(100000);
        }
        return fake.output;
    }

    Rig rig;
    TestTable staging;
    FakeConsole fake;
    LearnerConsole console{fake, rig.service, staging};
    std::size_t polls = 0;  // of the last type()
};

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(LearnerConsole, StatusAnswersWithEveryFieldAndThePrompt) {
    Terminal t;
    EXPECT_EQ(t.fake.output, kPrompt);
    const std::string reply = t.type("status");
    EXPECT_THAT(reply, HasSubstr("state: idle"));
    EXPECT_THAT(reply, HasSubstr("table: 0 of 256 states"));
    EXPECT_THAT(reply, HasSubstr("last: none"));
    EXPECT_THAT(reply, HasSubstr("branch: nap"));
    EXPECT_THAT(reply, HasSubstr("window: no counted assemblies yet"));
    EXPECT_TRUE(ends_with(reply, kPrompt));
    EXPECT_EQ(t.type(""), kPrompt);  // an empty line: just the prompt

    ASSERT_THAT(t.type("start 30"), HasSubstr("started a series of 30 assemblies"));
    EXPECT_THAT(t.type("status"), HasSubstr("series: assembly 1 of 30 (resetting offsets)"));
    t.rig.pump();
    const std::string done = t.type("status");
    EXPECT_THAT(done, HasSubstr("series: 30 of 30 done"));
    EXPECT_THAT(done, HasSubstr("last: "));
    EXPECT_THAT(done, HasSubstr("window: PI1 "));
    EXPECT_THAT(done, Not(HasSubstr("table: 0 of")));
}

TEST(LearnerConsole, UnknownCommandsAndWrongArgumentsAreNamed) {
    Terminal t;
    std::string reply = t.type("fly away");
    EXPECT_THAT(reply, HasSubstr("error: unknown command 'fly'"));
    EXPECT_THAT(reply, HasSubstr("status, start N, stop"));
    EXPECT_TRUE(ends_with(reply, kPrompt));
    EXPECT_THAT(t.type("table flip"), HasSubstr("error: unknown command 'table'"));
    EXPECT_THAT(t.type("status now"), HasSubstr("error: unknown command 'status'"));
    EXPECT_THAT(t.type("set a b c d e"), HasSubstr("error: too many words"));
    EXPECT_THAT(t.type("help"), HasSubstr("table load"));
}

TEST(LearnerConsole, ExitIsRefusedWhileASeriesRunsAndAcceptedWhenIdle) {
    Terminal t;
    ASSERT_THAT(t.type("start 30"), HasSubstr("started a series of 30 assemblies"));
    EXPECT_THAT(t.type("exit"),
                HasSubstr("error: a series is running (assembly 1 of 30); stop it first"));
    EXPECT_FALSE(t.console.exit_requested());
    ASSERT_THAT(t.type("stop"), HasSubstr("stopped during assembly 1"));
    EXPECT_THAT(t.type("exit now"), HasSubstr("error: unknown command 'exit'"));
    EXPECT_FALSE(t.console.exit_requested());
    const std::string reply = t.type("exit");
    EXPECT_THAT(reply, HasSubstr("back to the monitor"));
    EXPECT_TRUE(t.console.exit_requested());
    EXPECT_THAT(t.type("help"), HasSubstr("exit "));
}

TEST(LearnerConsole, StartChecksItsNumber) {
    Terminal t;
    EXPECT_THAT(t.type("start"), HasSubstr("error: start needs N"));
    EXPECT_THAT(t.type("start ten"), HasSubstr("error: bad number 'ten'"));
    EXPECT_THAT(t.type("start -3"), HasSubstr("error: bad number '-3'"));
    EXPECT_THAT(t.type("start 2.5"), HasSubstr("error: bad number '2.5'"));
    EXPECT_THAT(t.type("start 123456"), HasSubstr("error: bad number '123456'"));
    EXPECT_THAT(t.type("start 0"),
                HasSubstr("error: start 0 is out of range: N must be in 1..10000"));
    EXPECT_THAT(t.type("start 10001"), HasSubstr("error: start 10001 is out of range"));
    EXPECT_FALSE(t.rig.service.running());
    EXPECT_TRUE(t.rig.out.records.empty());

    EXPECT_THAT(t.type("start 10000"), HasSubstr("started a series of 10000"));
    EXPECT_THAT(t.type("start 5"),
                HasSubstr("error: a series is running (assembly 1 of 10000); stop it first"));
    EXPECT_EQ(t.rig.service.status().series_length, 10000u);
}

TEST(LearnerConsole, StopEndsTheSeries) {
    Terminal t;
    EXPECT_THAT(t.type("stop"), HasSubstr("error: no series is running"));
    t.type("start 20");
    t.rig.pump(30);
    while (t.rig.service.status().state != SeriesState::kMoving) {
        t.rig.pump(1);  // into an assembly's search
    }
    const std::uint32_t assembly = t.rig.service.status().assembly;
    EXPECT_THAT(t.type("stop"), HasSubstr("stopped during assembly " + std::to_string(assembly)));
    EXPECT_FALSE(t.rig.service.running());
    EXPECT_THAT(t.type("status"), HasSubstr("last: aborted (operator)"));
}

TEST(LearnerConsole, ProbeRunsApproachesAndListsTheirResults) {
    Terminal t;
    t.rig.out.on_probe_started = [&](std::uint32_t) { t.rig.goal = 0.05; };
    EXPECT_THAT(t.type("probe"),
                HasSubstr("error: probe needs N, the number of approaches (1..100)"));
    EXPECT_THAT(t.type("probe many"),
                HasSubstr("error: bad number 'many': probe takes an integer N in 1..100"));
    EXPECT_THAT(t.type("probe 0"),
                HasSubstr("error: probe 0 is out of range: N must be in 1..100"));
    EXPECT_THAT(t.type("probe 101"), HasSubstr("error: probe 101 is out of range"));
    EXPECT_FALSE(t.rig.service.running());
    EXPECT_EQ(t.type("probe results"), std::string("0 results\n") + kPrompt);

    EXPECT_THAT(t.type("set probe_travel 5"), HasSubstr("probe_travel = 5"));
    EXPECT_THAT(t.type("probe 3"),
                HasSubstr("started a probe of 3 approaches (increment 0.1 in, force limit 2 lb, "
                          "travel 5 in)"));
    EXPECT_THAT(t.type("status"), HasSubstr("probe: approach 1 of 3 (resetting offsets), 0 done"));
    EXPECT_THAT(t.type("start 2"),
                HasSubstr("error: a probe is running (approach 1 of 3); stop it first"));
    EXPECT_THAT(t.type("probe 2"), HasSubstr("error: a probe is running"));
    EXPECT_THAT(t.type("set probe_travel 4"), HasSubstr("cannot change while"));
    t.rig.pump();
    EXPECT_THAT(t.type("status"), HasSubstr("probe: 3 of 3 done"));

    const std::string results = t.type("probe results");
    const auto r = t.rig.out.probe_results();
    ASSERT_EQ(r.size(), 3u);
    char line[200];
    std::snprintf(line, sizeof line,
                  "approach 1: reached the limit (none), step %u, Z %.4f, F %.6f %.6f %.6f, "
                  "dF/dZ %.6f %.6f %.6f\n",
                  static_cast<unsigned>(r[0].step), r[0].z_in, r[0].fx, r[0].fz, r[0].ftheta,
                  r[0].dfx_dz, r[0].dfz_dz, r[0].dftheta_dz);
    EXPECT_EQ(results.rfind(line, 0), 0u) << results << "\nexpected " << line;
    EXPECT_THAT(results, HasSubstr("approach 3: reached the limit"));
    EXPECT_TRUE(ends_with(results, std::string("3 results\n") + kPrompt));

    // A series may follow, and refuses a probe while it runs; stop names what it stopped.
    ASSERT_THAT(t.type("start 2"), HasSubstr("started a series of 2"));
    EXPECT_THAT(t.type("probe 1"), HasSubstr("error: a series is running (assembly 1 of 2)"));
    EXPECT_THAT(t.type("stop"), HasSubstr("stopped during assembly 1"));
    t.type("probe 2");
    t.rig.pump(3);
    EXPECT_THAT(t.type("stop"), HasSubstr("stopped during approach 1"));
    EXPECT_THAT(t.type("probe results"), HasSubstr("approach 1: aborted (operator)"));
}

TEST(LearnerConsole, SetChangesAKeyAndNamesItsRangeWhenRefused) {
    Terminal t;
    EXPECT_THAT(t.type("set increment_z 0.05"), HasSubstr("increment_z = 0.05"));
    EXPECT_DOUBLE_EQ(t.rig.service.config().increment_z, 0.05);

    EXPECT_THAT(t.type("set increment_q 1"), HasSubstr("error: unknown key 'increment_q'"));
    EXPECT_THAT(t.type("set increment_z"), HasSubstr("error: set needs KEY VALUE"));
    EXPECT_THAT(t.type("set increment_z fast"),
                HasSubstr("error: increment_z = fast is not valid: expected a number in "
                          "[0.0001, 1]"));
    EXPECT_THAT(t.type("set increment_z 5"),
                HasSubstr("error: increment_z = 5 is out of range: expected a number in "
                          "[0.0001, 1]"));
    EXPECT_THAT(t.type("set increment_z nan"), HasSubstr("is not valid"));
    EXPECT_THAT(t.type("set ranges.fx.levels 2.5"),
                HasSubstr("error: ranges.fx.levels = 2.5 is not valid: expected an integer in "
                          "[2, 100]"));
    EXPECT_THAT(t.type("set ranges.fx.levels 101"), HasSubstr("is out of range"));
    EXPECT_THAT(t.type("set bold_move maybe"),
                HasSubstr("error: bold_move = maybe is not valid: expected on or off"));
    EXPECT_THAT(t.type("set state_set eight"),
                HasSubstr("expected one of default5 full7 test5 test6"));
    EXPECT_DOUBLE_EQ(t.rig.service.config().increment_z, 0.05);  // no refusal changed it

    EXPECT_THAT(t.type("set bold_move on"), HasSubstr("bold_move = on"));
    EXPECT_TRUE(t.rig.service.config().bold_move);
    EXPECT_THAT(t.type("set state_set test5"), HasSubstr("state_set = test5"));
    EXPECT_EQ(t.rig.service.config().state_set, lrn::StateSet::kTest5);
    EXPECT_THAT(t.type("set seed 77"), HasSubstr("seed = 77"));
    EXPECT_EQ(t.rig.service.settings().seed, 77u);
    EXPECT_THAT(t.type("set heartbeat_ms 250"), HasSubstr("heartbeat_ms = 250"));
    EXPECT_EQ(t.rig.service.settings().heartbeat_period, 250000u);
}

TEST(LearnerConsole, SetRefusesAConfigurationThatWouldNotValidate) {
    Terminal t;
    // Within its own range, but above ranges.fx.max (4): the state range would be empty.
    const std::string reply = t.type("set ranges.fx.min 5");
    EXPECT_THAT(reply, HasSubstr("error: ranges.fx.min = 5 refused: ranges.fx would be invalid"));
    EXPECT_DOUBLE_EQ(t.rig.service.config().ranges[0].min, -4.0);
    t.type("set hysteresis on");
    EXPECT_THAT(t.type("set lower_force_limit 3"),
                HasSubstr("refused: lower_force_limit would be invalid"));
}

TEST(LearnerConsole, SetWhileRunningOnlyTakesLiveKeys) {
    Terminal t;
    t.type("start 3");
    EXPECT_THAT(t.type("set force_limit 3"),
                HasSubstr("error: force_limit cannot change while a series runs (stop first)"));
    EXPECT_DOUBLE_EQ(t.rig.service.config().force_limit, 2.0);
    EXPECT_THAT(t.type("set use_experience off"), HasSubstr("use_experience = off"));
    EXPECT_FALSE(t.rig.service.config().use_experience);
}

TEST(LearnerConsole, EveryKeyIsListedAndTakesItsOwnValueBack) {
    Terminal t;
    const std::string list = t.type("set");
    for (const ConfigKey& key : config_keys()) {
        EXPECT_THAT(list, HasSubstr(std::string(key.name) + " = ")) << key.name;
        Parameters p{t.rig.service.config(), t.rig.service.settings()};
        char value[32];
        format_value(key, key.get(p), value, sizeof(value));
        const std::string reply = t.type(std::string("set ") + key.name + " " + value);
        EXPECT_THAT(reply, Not(HasSubstr("error:"))) << reply;
    }
    EXPECT_THAT(list, HasSubstr("ranges.dftheta_dz.levels = 6 (an integer in [2, 100])"));
    EXPECT_THAT(list, HasSubstr("use_experience = on (on or off"));
    EXPECT_THAT(list, HasSubstr(", live)"));
}

TEST(LearnerConsole, AnOverlongLineIsRefusedWholeAndNothingElseIsLost) {
    Terminal t;
    const std::string overlong = "start 5" + std::string(LineReader::kCapacity, ' ') + "x";
    const std::string reply = t.type(overlong);
    EXPECT_THAT(reply, HasSubstr("error: line longer than 160 characters ignored"));
    EXPECT_TRUE(ends_with(reply, kPrompt));
    EXPECT_FALSE(t.rig.service.running());
    // Exactly at capacity is still a line.
    EXPECT_THAT(t.type("status" + std::string(LineReader::kCapacity - 6, ' ')),
                HasSubstr("state: idle"));
    EXPECT_THAT(t.type("start 2", "\r\n"), HasSubstr("started a series of 2"));
    EXPECT_THAT(t.type("status", "\r"), HasSubstr("state: running"));
}

TEST(LearnerConsole, TableDumpStreamsFigure25RowsThenEnd) {
    Terminal t;
    EXPECT_EQ(t.type("table dump"), std::string("end\n") + kPrompt);
    t.type("start 10");
    t.rig.pump();
    ASSERT_GT(t.rig.table->size(), 0u);
    EXPECT_EQ(t.type("table dump"), t.rig.table_text() + "end\n" + kPrompt);
}

// Loads `count` distinct rows of the default state set's five indices.
void load_rows(Terminal& t, int count) {
    ASSERT_THAT(t.type("table load"), HasSubstr("then 'end'"));
    for (int i = 0; i < count; ++i) {
        char row[80];
        std::snprintf(row, sizeof row, "%d %d 0 0 0 1 0 0 0 0 0 0 0 0 0 %d", i % 9, i / 9, i + 1);
        ASSERT_EQ(t.type(row), kTablePrompt) << row;
    }
    ASSERT_THAT(t.type("end"), HasSubstr("table loaded"));
}

TEST(LearnerConsole, LongRepliesComeOutWholeInPiecesThatFitTheConsole) {
    Terminal t;
    load_rows(t, 60);
    const std::string rows = t.rig.table_text();
    ASSERT_GT(rows.size(), 2 * FakeConsole::kCapacity);  // more than the queue holds

    EXPECT_EQ(t.type("table dump"), rows + "end\n" + kPrompt);
    EXPECT_GT(t.polls, rows.size() / FakeConsole::kCapacity);  // it took several passes
    const std::string keys = t.type("set");
    EXPECT_GT(keys.size(), FakeConsole::kCapacity);
    EXPECT_THAT(keys, HasSubstr("heartbeat_ms = "));
    EXPECT_TRUE(ends_with(keys, kPrompt));
    EXPECT_THAT(t.type("help"), HasSubstr("exit            leave the image"));
    EXPECT_EQ(t.fake.dropped(), 0u);
    EXPECT_THAT(t.type("status"), HasSubstr("console characters dropped 0\n"));
}

TEST(LearnerConsole, ALineTypedDuringALongReplyIsAnsweredAfterIt) {
    Terminal t;
    load_rows(t, 60);
    const std::string rows = t.rig.table_text();
    ASSERT_GT(rows.size(), 2 * FakeConsole::kCapacity);
    t.fake.output.clear();
    for (char c : std::string("table dump\nstatus\n")) {
        t.fake.input.push_back(c);
    }
    t.console.poll();
    EXPECT_TRUE(t.console.replying());
    EXPECT_FALSE(t.fake.input.empty());  // status waits in the receiver
    const std::string first = t.fake.output;
    const std::string reply = first + t.type("");
    EXPECT_EQ(reply.find(rows + "end\n" + kPrompt), 0u);
    EXPECT_THAT(reply.substr(rows.size()), HasSubstr("state: idle"));
    EXPECT_TRUE(ends_with(reply, std::string(kPrompt) + kPrompt));  // status's, the empty line's
    EXPECT_EQ(t.fake.dropped(), 0u);
}

TEST(LearnerConsole, CharactersTheConsoleDroppedShowInStatus) {
    Terminal t;
    t.fake.write("x", 1);
    std::string flood(FakeConsole::kCapacity, 'y');
    t.fake.write(flood.data(), flood.size());  // one character more than fits
    EXPECT_THAT(t.type("status"), HasSubstr("console characters dropped 1\n"));
}

TEST(LearnerConsole, TableLoadReplacesTheTableOnlyWhenEveryRowIsGood) {
    Terminal t;
    t.type("start 10");
    t.rig.pump();
    const std::string rows = t.rig.table_text();
    const std::size_t size = t.rig.table->size();
    ASSERT_GT(size, 2u);

    // A good load of a different table: two rows of it, saved to the memory board.
    EXPECT_THAT(t.type("table load"), HasSubstr("then 'end'"));
    EXPECT_EQ(t.type("0 1 2 3 4 -2 0 0 0 0 0 0 0 0 0 1"), kTablePrompt);
    EXPECT_EQ(t.type(""), kTablePrompt);
    EXPECT_EQ(t.type("5 5 5 5 5 3 1 0 0 0 0 0 0 0 0 2"), kTablePrompt);
    const std::uint32_t generation = t.rig.service.status().table_generation;
    std::string reply = t.type("end");
    EXPECT_THAT(reply, HasSubstr("table loaded: 2 states, saved"));
    EXPECT_TRUE(ends_with(reply, kPrompt));
    EXPECT_EQ(t.rig.table_text(),
              "0 1 2 3 4 -2 0 0 0 0 0 0 0 0 0 1\n5 5 5 5 5 3 1 0 0 0 0 0 0 0 0 2\n");
    EXPECT_EQ(t.rig.service.status().table_generation, generation + 1);

    // Dump -> load gives the learned table back.
    t.type("table load");
    for (std::size_t at = 0; at < rows.size();) {
        const std::size_t nl = rows.find('\n', at);
        t.type(rows.substr(at, nl - at));
        at = nl + 1;
    }
    EXPECT_THAT(t.type("end"), HasSubstr("table loaded: " + std::to_string(size) + " states"));
    EXPECT_EQ(t.rig.table_text(), rows);
}

TEST(LearnerConsole, ABadRowIsReportedWithItsLineNumberAndTheTableIsUnchanged) {
    struct Case {
        std::string bad_line;
        std::string why;
    };
    const Case cases[] = {
        {"0 1 2 3 4 x 0 0 0 0 0 0 0 0 0 1", "error: line 3: bad number"},
        {"0 1 2 3 4 0 0 1", "error: line 3: wrong number of fields"},
        {"0 1 2 3 4 0 0 0 0 0 0 0 0 0 0 0", "error: line 3: zero visits"},
        {"0 1 2 3 4 -2 0 0 0 0 0 0 0 0 0 1", "error: line 3: duplicate state"},
        {"0 1 2 3 4 5 6 -2 0 0 0 0 0 0 0 0 0 1", "error: line 3: 7 indices, the state set needs 5"},
        {std::string(200, '1'), "error: line 3: longer than 160 characters"},
    };
    for (const Case& c : cases) {
        Terminal t;
        t.type("start 5");
        t.rig.pump();
        const std::string before = t.rig.table_text();
        const std::uint32_t generation = t.rig.service.status().table_generation;

        t.type("table load");
        EXPECT_EQ(t.type("0 1 2 3 4 -2 0 0 0 0 0 0 0 0 0 1"), kTablePrompt);
        EXPECT_EQ(t.type("1 1 1 1 1 -2 0 0 0 0 0 0 0 0 0 1"), kTablePrompt);
        const std::string reply = t.type(c.bad_line);
        EXPECT_THAT(reply, HasSubstr(c.why)) << c.bad_line;
        EXPECT_TRUE(ends_with(reply, kTablePrompt));
        EXPECT_EQ(t.type("2 2 2 2 2 -2 0 0 0 0 0 0 0 0 0 1"), kTablePrompt);  // read, ignored
        EXPECT_THAT(t.type("end"),
                    HasSubstr("error: table load refused (first bad line 3); the table is "
                              "unchanged"));
        EXPECT_EQ(t.rig.table_text(), before);
        EXPECT_EQ(t.rig.service.status().table_generation, generation);
        EXPECT_THAT(t.type("status"), HasSubstr("state: idle"));  // back to commands
    }
}

TEST(LearnerConsole, TableLoadIsRefusedWhileASeriesRuns) {
    Terminal t;
    t.type("start 3");
    EXPECT_THAT(t.type("table load"), HasSubstr("error: table load refused while a series runs"));
    // Not in load mode: a row is not a command.
    const std::string reply = t.type("0 1 2 3 4 -2 0 0 0 0 0 0 0 0 0 1");
    EXPECT_THAT(reply, HasSubstr("error: "));
    EXPECT_TRUE(ends_with(reply, kPrompt));
}

TEST(LearnerConsole, StateSetCannotChangeUnderATableOfAnotherShape) {
    Terminal t;
    t.type("start 5");
    t.rig.pump();
    ASSERT_GT(t.rig.table->size(), 0u);
    EXPECT_THAT(t.type("set state_set full7"),
                HasSubstr("error: state_set full7 has 7-index states but the table holds "
                          "5-index ones"));
    EXPECT_EQ(t.rig.service.config().state_set, lrn::StateSet::kDefault5);
    t.type("table load");
    t.type("end");  // an empty table
    EXPECT_THAT(t.type("set state_set full7"), HasSubstr("state_set = full7"));
}

}  // namespace
}  // namespace mitpar::firmware::learner
