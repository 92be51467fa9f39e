#include "host_sim/sweep/toml_values.hpp"

#include <charconv>
#include <sstream>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/plant/config_table.hpp"

namespace mitpar::sweep {

toml::table parse_toml(const std::string& text, const std::string& name) {
    try {
        return toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw plant::ConfigError(plant::where(name, e.source()) + ": " +
                                 std::string(e.description()));
    }
}

std::string shown_value(const toml::node& value) {
    if (const auto text = value.value_exact<std::string>()) {
        return *text;
    }
    if (const auto number = value.value_exact<double>()) {
        // The shortest text that reads back as the same double (0.3, not
        // 0.29999999999999999), with a point so that it stays a float.
        char text[64];
        const auto end = std::to_chars(text, text + sizeof(text), *number).ptr;
        std::string shown(text, end);
        return shown.find_first_of(".en") == std::string::npos ? shown + ".0" : shown;
    }
    std::ostringstream out;
    value.visit([&](const auto& v) { out << v; });
    return out.str();
}

std::string toml_value_text(const std::string& value) {
    try {
        const toml::table t = toml::parse("v = " + value);
        if (t.size() == 1 && t.contains("v")) {
            return value;
        }
    } catch (const toml::parse_error&) {
    }
    std::string quoted = "\"";
    for (char c : value) {
        quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    }
    return quoted + "\"";
}

toml::table parse_toml_value(const std::string& text) {
    return toml::parse("v = " + text);
}

void put_at_key(toml::table& root, const std::string& key, toml::node&& value) {
    toml::table* table = &root;
    std::size_t begin = 0;
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', begin)) {
        const std::string part = key.substr(begin, dot - begin);
        begin = dot + 1;
        toml::table* next = table->get_as<toml::table>(part);
        if (next == nullptr) {
            next = table->insert_or_assign(part, toml::table{}).first->second.as_table();
        }
        table = next;
    }
    const std::string leaf = key.substr(begin);
    value.visit([&](auto& v) { table->insert_or_assign(leaf, std::move(v)); });
}

}  // namespace mitpar::sweep
