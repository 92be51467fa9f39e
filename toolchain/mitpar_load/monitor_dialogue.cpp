#include "toolchain/mitpar_load/monitor_dialogue.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mitpar::load {

namespace {

class TableReader {
  public:
    TableReader(const toml::table& table, const std::string& source)
        : table_(table), source_(source) {}

    void read(const char* key, std::string& out) { out = get<std::string>(key, out, "a string"); }
    void read(const char* key, bool& out) { out = get<bool>(key, out, "true or false"); }
    void read(const char* key, int& out) {
        out = static_cast<int>(get<std::int64_t>(key, out, "an integer"));
    }
    void read(const char* key, std::vector<std::string>& out) {
        seen_.push_back(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr)
            return;
        const toml::array* array = node->as_array();
        if (array == nullptr)
            fail(key, *node, "an array of strings");
        out.clear();
        for (const toml::node& item : *array) {
            if (!item.is_string())
                fail(key, item, "an array of strings");
            out.push_back(item.as_string()->get());
        }
    }

    void reject_unknown_keys() const {
        for (const auto& [key, node] : table_) {
            if (std::find(seen_.begin(), seen_.end(), key.str()) == seen_.end())
                throw std::runtime_error(fmt::format("{}:{}: unknown key '{}'", source_,
                                                     node.source().begin.line, key.str()));
        }
    }

  private:
    template <typename T, typename Default>
    T get(const char* key, const Default& fallback, const char* expected) {
        seen_.push_back(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr)
            return static_cast<T>(fallback);
        const std::optional<T> value = node->value_exact<T>();
        if (!value)
            fail(key, *node, expected);
        return *value;
    }

    [[noreturn]] void fail(const char* key, const toml::node& node, const char* expected) const {
        std::ostringstream shown;
        node.visit([&](auto&& value) { shown << value; });
        throw std::runtime_error(fmt::format("{}:{}: key '{}' must be {}, not {}", source_,
                                             node.source().begin.line, key, expected, shown.str()));
    }

    const toml::table& table_;
    const std::string& source_;
    std::vector<std::string> seen_;
};

}  // namespace

MonitorDialogue parse_dialogue(const std::string& toml_text, const std::string& source) {
    toml::table table;
    try {
        table = toml::parse(toml_text, source);
    } catch (const toml::parse_error& error) {
        throw std::runtime_error(
            fmt::format("{}:{}: {}", source, error.source().begin.line, error.description()));
    }
    MonitorDialogue dialogue;
    TableReader reader(table, source);
    reader.read("name", dialogue.name);
    reader.read("wake", dialogue.wake);
    reader.read("wake_attempts", dialogue.wake_attempts);
    reader.read("prompt", dialogue.prompt);
    reader.read("load_command", dialogue.load_command);
    reader.read("go_command", dialogue.go_command);
    reader.read("line_end", dialogue.line_end);
    reader.read("command_echo", dialogue.command_echo);
    reader.read("record_echo", dialogue.record_echo);
    reader.read("record_ack", dialogue.record_ack);
    reader.read("load_done", dialogue.load_done);
    reader.read("error_replies", dialogue.error_replies);
    reader.reject_unknown_keys();
    if (dialogue.prompt.empty())
        throw std::runtime_error(fmt::format("{}: key 'prompt' must not be empty", source));
    if (dialogue.wake_attempts < 1)
        throw std::runtime_error(fmt::format("{}: key 'wake_attempts' must be at least 1, not {}",
                                             source, dialogue.wake_attempts));
    return dialogue;
}

MonitorDialogue load_dialogue(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(fmt::format("{}: cannot open monitor dialogue file", path));
    std::ostringstream text;
    text << in.rdbuf();
    return parse_dialogue(text.str(), path);
}

}  // namespace mitpar::load
