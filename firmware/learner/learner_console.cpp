#include "firmware/learner/learner_console.hpp"

#include <cstdarg>
#include <cstring>

#include "firmware/common/decimal_text.hpp"
#include "firmware/common/integer_printf.hpp"
#include "firmware/learner/config_keys.hpp"
#include "learner/state_space.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

bool is(const char* text, std::size_t length, const char* word) {
    return std::strlen(word) == length && std::strncmp(text, word, length) == 0;
}

bool blank(char c) {
    return c == ' ' || c == '\t';
}

// A decimal count of at most five digits (N <= kMaxSeriesLength needs no more).
bool parse_count(const char* text, std::size_t length, std::uint32_t* out) {
    if (length == 0 || length > 5) {
        return false;
    }
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < length; ++i) {
        if (text[i] < '0' || text[i] > '9') {
            return false;
        }
        value = value * 10 + static_cast<std::uint32_t>(text[i] - '0');
    }
    *out = value;
    return true;
}

}  // namespace

LearnerConsole::LearnerConsole(hal::Console& console, LearnerService& service,
                               lrn::StateTable& staging)
    : console_(console), service_(service), staging_(staging) {}

void LearnerConsole::print(const char* format, ...) {
    char buffer[256];
    std::va_list args;
    va_start(args, format);
    const int written = vformat_text(buffer, sizeof(buffer), format, args);
    va_end(args);
    if (written > 0) {
        const auto n = static_cast<std::size_t>(written);
        console_.write(buffer, n < sizeof(buffer) ? n : sizeof(buffer) - 1);
    }
}

void LearnerConsole::prompt() {
    const char* p = loading_ ? kTablePrompt : kPrompt;
    console_.write(p, std::strlen(p));
}

void LearnerConsole::begin() {
    prompt();
}

void LearnerConsole::poll(std::size_t budget) {
    console_.service();
    continue_reply();
    reader_.poll(
        console_, budget,
        [this] { return reply_ == Reply::kNone && console_.room() >= kReplyRoom; },
        [this](const char* text, std::size_t length) { on_line(text, length); },
        [this] { on_overlong(); });
    continue_reply();
    console_.service();
}

void LearnerConsole::begin_reply(Reply reply) {
    reply_ = reply;
    reply_next_ = 0;
}

void LearnerConsole::continue_reply() {
    for (std::size_t pieces = 0;
         reply_ != Reply::kNone && pieces < kPiecesPerPass && console_.room() >= kPieceRoom;
         ++pieces) {
        if (write_piece(reply_, reply_next_)) {
            ++reply_next_;
        } else {
            reply_ = Reply::kNone;
            prompt();
        }
    }
}

bool LearnerConsole::write_piece(Reply reply, std::size_t index) {
    switch (reply) {
        case Reply::kStatus:
            return status_piece(index);
        case Reply::kHelp:
            return help_piece(index);
        case Reply::kKeys:
            return key_piece(index);
        case Reply::kDump:
            return dump_piece(index);
        case Reply::kProbeResults:
            return probe_result_piece(index);
        case Reply::kNone:
            break;
    }
    return false;
}

void LearnerConsole::on_overlong() {
    if (loading_) {
        loader_.overlong_line();
        print("error: line %u: longer than %u characters\n",
              static_cast<unsigned>(loader_.error_line()),
              static_cast<unsigned>(LineReader::kCapacity));
    } else {
        print("error: line longer than %u characters ignored\n",
              static_cast<unsigned>(LineReader::kCapacity));
    }
    prompt();
}

void LearnerConsole::on_line(const char* text, std::size_t length) {
    Token tokens[kMaxTokens + 1];
    std::size_t count = 0;
    for (std::size_t i = 0; i < length && count <= kMaxTokens;) {
        if (blank(text[i])) {
            ++i;
            continue;
        }
        tokens[count].text = text + i;
        while (i < length && !blank(text[i])) {
            ++i;
        }
        tokens[count].length = static_cast<std::size_t>(text + i - tokens[count].text);
        ++count;
    }
    if (loading_) {
        if (count == 1 && is(tokens[0].text, tokens[0].length, "end")) {
            finish_load();
        } else {
            load_line(text, length);
        }
    } else if (count > kMaxTokens) {
        print("error: too many words (at most %u)\n", static_cast<unsigned>(kMaxTokens));
    } else if (count > 0) {
        execute(tokens, count);
    }
    if (reply_ == Reply::kNone) {
        prompt();  // a long reply ends with its own
    }
}

void LearnerConsole::execute(const Token* t, std::size_t count) {
    const Token& verb = t[0];
    const bool table = is(verb.text, verb.length, "table");
    if (is(verb.text, verb.length, "status") && count == 1) {
        status_ = service_.status();
        begin_reply(Reply::kStatus);
    } else if (is(verb.text, verb.length, "start")) {
        start(t, count);
    } else if (is(verb.text, verb.length, "stop") && count == 1) {
        stop();
    } else if (is(verb.text, verb.length, "exit") && count == 1) {
        exit();
    } else if (is(verb.text, verb.length, "probe") && count == 2 &&
               is(t[1].text, t[1].length, "results")) {
        begin_reply(Reply::kProbeResults);
    } else if (is(verb.text, verb.length, "probe")) {
        probe(t, count);
    } else if (is(verb.text, verb.length, "set")) {
        set(t, count);
    } else if (table && count == 2 && is(t[1].text, t[1].length, "dump")) {
        begin_reply(Reply::kDump);
    } else if (table && count == 2 && is(t[1].text, t[1].length, "load")) {
        begin_load();
    } else if (is(verb.text, verb.length, "help") && count == 1) {
        begin_reply(Reply::kHelp);
    } else {
        print(
            "error: unknown command '%.*s'; commands: status, start N, stop, probe N, "
            "probe results, set KEY VALUE, table dump, table load, exit, help\n",
            static_cast<int>(verb.length), verb.text);
    }
}

bool LearnerConsole::help_piece(std::size_t index) {
    static constexpr const char* kLines[] = {
        "status          series state, assembly, branch, table, last outcome, PI1/PI2\n",
        nullptr,  // start N
        "stop            end the running assembly and the series (or the probe)\n",
        nullptr,  // probe N
        "probe results   the last probe's results, one line per approach\n",
        "set             list the keys, their values and allowed ranges\n",
        "set KEY VALUE   change one key\n",
        "table dump      the table as Figure 2.5 rows, then 'end'\n",
        "table load      Figure 2.5 rows up to a line 'end'; replaces the table if all are "
        "good\n",
        "exit            leave the image for the ROM monitor (not while a series runs)\n",
    };
    if (index >= sizeof kLines / sizeof kLines[0]) {
        return false;
    }
    if (index == 1) {
        print("start N         run N assemblies (1..%u)\n",
              static_cast<unsigned>(kMaxSeriesLength));
    } else if (index == 3) {
        print("probe N         N approaches to the force limit, the sec. 4.1 probe (1..%u)\n",
              static_cast<unsigned>(kMaxProbeApproaches));
    } else {
        console_.write(kLines[index], std::strlen(kLines[index]));
    }
    return true;
}

bool LearnerConsole::status_piece(std::size_t index) {
    const LearnerStatus& s = status_;
    switch (index) {
        case 0:
            print("state: %s\n", s.state == SeriesState::kIdle ? "idle" : "running");
            return true;
        case 1:
            if (s.kind == RunKind::kProbe) {
                if (s.state != SeriesState::kIdle) {
                    print("probe: approach %u of %u (%s), %u done\n",
                          static_cast<unsigned>(s.assembly), static_cast<unsigned>(s.series_length),
                          to_string(s.state), static_cast<unsigned>(s.completed));
                } else {
                    print("probe: %u of %u done\n", static_cast<unsigned>(s.completed),
                          static_cast<unsigned>(s.series_length));
                }
            } else if (s.state != SeriesState::kIdle) {
                print("series: assembly %u of %u (%s), %u done, %u inserted\n",
                      static_cast<unsigned>(s.assembly), static_cast<unsigned>(s.series_length),
                      to_string(s.state), static_cast<unsigned>(s.completed),
                      static_cast<unsigned>(s.inserted));
            } else {
                print("series: %u of %u done, %u inserted\n", static_cast<unsigned>(s.completed),
                      static_cast<unsigned>(s.series_length), static_cast<unsigned>(s.inserted));
            }
            return true;
        case 2:
            if (s.stopped_between != protocol::AssemblyReason::kNone) {
                print("stopped: between assemblies (%s)\n", to_string(s.stopped_between));
            }
            return true;
        case 3:
            print("branch: %s (move %u)\n", to_string(s.branch), static_cast<unsigned>(s.move_id));
            return true;
        case 4:
            print("table: %u of %u states, stored generation %u\n",
                  static_cast<unsigned>(s.table_size), static_cast<unsigned>(s.table_capacity),
                  static_cast<unsigned>(s.table_generation));
            return true;
        case 5:
            if (s.have_last) {
                print("last: %s (%s)\n", to_string(s.last_outcome), to_string(s.last_reason));
            } else {
                print("last: none\n");
            }
            return true;
        case 6:
            if (s.have_window) {
                char pi1[kDecimalTextCapacity] = "n/a";
                char pi2[kDecimalTextCapacity] = "n/a";
                if (s.window.pi1_valid) {
                    format_fixed(s.window.pi1, 3, pi1, sizeof(pi1));
                }
                if (s.window.pi2_valid) {
                    format_fixed(s.window.pi2, 3, pi2, sizeof(pi2));
                }
                print("window: PI1 %s PI2 %s over the last %u counted assemblies\n", pi1, pi2,
                      static_cast<unsigned>(s.window_assemblies));
            } else {
                print("window: no counted assemblies yet\n");
            }
            return true;
        case 7:
            print(
                "counters: stale %u, ignored aborts %u, send failures %u, save failures %u, "
                "states rejected %u, heartbeats %u, console characters dropped %lu\n",
                static_cast<unsigned>(s.stale_messages), static_cast<unsigned>(s.ignored_aborts),
                static_cast<unsigned>(s.send_failures), static_cast<unsigned>(s.save_failures),
                static_cast<unsigned>(s.states_rejected), static_cast<unsigned>(s.heartbeats),
                static_cast<unsigned long>(console_.dropped()));
            return true;
        default:
            return false;
    }
}

bool LearnerConsole::take_count(const Token* t, std::size_t count, const char* what,
                                std::uint32_t most, std::uint32_t* n) {
    const Token& verb = t[0];
    const int length = static_cast<int>(verb.length);
    if (count != 2) {
        print("error: %.*s needs N, the number of %s (1..%u)\n", length, verb.text, what,
              static_cast<unsigned>(most));
        return false;
    }
    if (!parse_count(t[1].text, t[1].length, n)) {
        print("error: bad number '%.*s': %.*s takes an integer N in 1..%u\n",
              static_cast<int>(t[1].length), t[1].text, length, verb.text,
              static_cast<unsigned>(most));
        return false;
    }
    if (refuse_while_running()) {
        return false;
    }
    if (*n == 0 || *n > most) {
        print("error: %.*s %u is out of range: N must be in 1..%u\n", length, verb.text,
              static_cast<unsigned>(*n), static_cast<unsigned>(most));
        return false;
    }
    return true;
}

void LearnerConsole::start(const Token* t, std::size_t count) {
    std::uint32_t n = 0;
    if (take_count(t, count, "assemblies", kMaxSeriesLength, &n) &&
        service_.start(n) == hal::Status::kOk) {
        print("started a series of %u assemblies\n", static_cast<unsigned>(n));
    }
}

bool LearnerConsole::refuse_while_running() {
    if (!service_.running()) {
        return false;
    }
    const LearnerStatus s = service_.status();
    const bool probe = s.kind == RunKind::kProbe;
    print("error: a %s is running (%s %u of %u); stop it first\n", probe ? "probe" : "series",
          probe ? "approach" : "assembly", static_cast<unsigned>(s.assembly),
          static_cast<unsigned>(s.series_length));
    return true;
}

void LearnerConsole::stop() {
    if (!service_.running()) {
        print("error: no series is running (nor a probe)\n");
        return;
    }
    const LearnerStatus s = service_.status();
    service_.stop();
    print("stopped during %s %u\n", s.kind == RunKind::kProbe ? "approach" : "assembly",
          static_cast<unsigned>(s.assembly));
}

void LearnerConsole::probe(const Token* t, std::size_t count) {
    std::uint32_t n = 0;
    if (take_count(t, count, "approaches", kMaxProbeApproaches, &n) &&
        service_.probe(n) == hal::Status::kOk) {
        char increment[kDecimalTextCapacity];
        char limit[kDecimalTextCapacity];
        char travel[kDecimalTextCapacity];
        format_general(service_.config().increment_z, increment, sizeof increment);
        format_general(service_.config().force_limit, limit, sizeof limit);
        format_general(service_.settings().probe_travel, travel, sizeof travel);
        print(
            "started a probe of %u approaches (increment %s in, force limit %s lb, travel %s in)\n",
            static_cast<unsigned>(n), increment, limit, travel);
    }
}

bool LearnerConsole::probe_result_piece(std::size_t index) {
    const std::size_t n = service_.status().probe_results;
    if (index > n) {
        return false;
    }
    if (index == n) {
        print("%u results\n", static_cast<unsigned>(n));
        return true;
    }
    const protocol::ProbeRecord& r = service_.probe_result(index);
    const float values[] = {r.fx, r.fz, r.ftheta, r.dfx_dz, r.dfz_dz, r.dftheta_dz};
    char z[kDecimalTextCapacity];
    char v[6][kDecimalTextCapacity];
    format_fixed(static_cast<double>(r.z_in), 4, z, sizeof z);
    for (std::size_t i = 0; i < 6; ++i) {
        format_fixed(static_cast<double>(values[i]), 6, v[i], sizeof v[i]);
    }
    print("approach %u: %s (%s), step %u, Z %s, F %s %s %s, dF/dZ %s %s %s\n",
          static_cast<unsigned>(r.number), to_string(r.outcome), to_string(r.reason),
          static_cast<unsigned>(r.step), z, v[0], v[1], v[2], v[3], v[4], v[5]);
    return true;
}

void LearnerConsole::exit() {
    if (refuse_while_running()) {
        return;
    }
    exit_requested_ = true;
    print("back to the monitor\n");
}

bool LearnerConsole::key_piece(std::size_t index) {
    const auto keys = config_keys();
    if (index >= keys.size()) {
        return false;
    }
    const ConfigKey& key = keys[index];
    Parameters p{service_.config(), service_.settings()};
    char value[32];
    char range[64];
    format_value(key, key.get(p), value, sizeof(value));
    describe_range(key, range, sizeof(range));
    print("%s = %s (%s%s)\n", key.name, value, range, key.live ? ", live" : "");
    return true;
}

void LearnerConsole::set(const Token* t, std::size_t count) {
    if (count == 1) {
        begin_reply(Reply::kKeys);
        return;
    }
    if (count != 3) {
        print("error: set needs KEY VALUE ('set' alone lists the keys)\n");
        return;
    }
    const ConfigKey* key = find_key(t[1].text, t[1].length);
    if (key == nullptr) {
        print("error: unknown key '%.*s' ('set' alone lists the keys)\n",
              static_cast<int>(t[1].length), t[1].text);
        return;
    }
    char range[64];
    describe_range(*key, range, sizeof(range));
    double value = 0.0;
    const ValueError error = parse_value(*key, t[2].text, t[2].length, &value);
    if (error != ValueError::kOk) {
        print("error: %s = %.*s %s: expected %s\n", key->name, static_cast<int>(t[2].length),
              t[2].text, error == ValueError::kOutOfRange ? "is out of range" : "is not valid",
              range);
        return;
    }
    if (service_.running() && !key->live) {
        print("error: %s cannot change while a series runs (stop first)\n", key->name);
        return;
    }
    Parameters p{service_.config(), service_.settings()};
    key->set(p, value);
    const lrn::StateTable& table = service_.table();
    const std::uint8_t needs = lrn::layout_of(p.config.state_set).count;
    if (key->kind == KeyKind::kStateSet && table.size() != 0 && table.at(0).key.count != needs) {
        print(
            "error: state_set %.*s has %u-index states but the table holds %u-index ones; "
            "load a matching (or empty) table first\n",
            static_cast<int>(t[2].length), t[2].text, static_cast<unsigned>(needs),
            static_cast<unsigned>(table.at(0).key.count));
        return;
    }
    lrn::ConfigField bad = lrn::ConfigField::kNone;
    if (service_.configure(p.config, &bad) != hal::Status::kOk) {
        print(
            "error: %s = %.*s refused: %s would be invalid (check min < max, "
            "lower_force_limit < force_limit); nothing changed\n",
            key->name, static_cast<int>(t[2].length), t[2].text, lrn::field_name(bad));
        return;
    }
    service_.set_settings(p.settings);
    char shown[32];
    format_value(*key, key->get(p), shown, sizeof(shown));
    print("%s = %s\n", key->name, shown);
}

bool LearnerConsole::dump_piece(std::size_t index) {
    const lrn::StateTable& table = service_.table();
    if (index > table.size()) {
        return false;
    }
    if (index == table.size()) {
        print("end\n");
        return true;
    }
    char row[LineReader::kCapacity + 1];
    const std::size_t n = lrn::format_row(table.at(index), row, sizeof(row));
    console_.write(row, n);
    return true;
}

void LearnerConsole::begin_load() {
    if (service_.running()) {
        print("error: table load refused while a series runs (stop first)\n");
        return;
    }
    const std::uint8_t indices = lrn::layout_of(service_.config().state_set).count;
    loader_.begin(staging_, indices);
    loading_ = true;
    print("send Figure 2.5 rows of %u indices, 10 distances and the visits, then 'end'\n",
          static_cast<unsigned>(indices));
}

void LearnerConsole::load_line(const char* text, std::size_t length) {
    const bool was_failed = loader_.failed();
    loader_.line(text, length);
    if (was_failed || !loader_.failed()) {
        return;
    }
    const auto line = static_cast<unsigned>(loader_.error_line());
    if (loader_.error() == LoadError::kDimension) {
        print("error: line %u: %u indices, the state set needs %u\n", line,
              static_cast<unsigned>(loader_.found_indices()),
              static_cast<unsigned>(loader_.expected_indices()));
    } else {
        print("error: line %u: %s\n", line, lrn::text_status_name(loader_.text_status()));
    }
}

void LearnerConsole::finish_load() {
    loading_ = false;
    if (loader_.failed()) {
        print(
            "error: table load refused (first bad line %u); the table is unchanged (%u "
            "states)\n",
            static_cast<unsigned>(loader_.error_line()),
            static_cast<unsigned>(service_.table().size()));
        return;
    }
    bool saved = false;
    const hal::Status replaced = service_.replace_table(staging_, &saved);
    if (replaced == hal::Status::kNotReady) {
        print(
            "error: a series runs, or the last assembly's save is not done; the table is "
            "unchanged\n");
        return;
    }
    if (replaced != hal::Status::kOk) {
        print("error: %u rows do not fit the table (%u states); the table is unchanged\n",
              static_cast<unsigned>(loader_.rows()),
              static_cast<unsigned>(service_.table().capacity()));
        return;
    }
    print("table loaded: %u states, %s\n", static_cast<unsigned>(service_.table().size()),
          saved ? "saved" : "NOT saved (no store, or it does not fit)");
}

}  // namespace mitpar::firmware::learner
