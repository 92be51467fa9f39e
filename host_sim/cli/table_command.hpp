#pragma once
// `mitpar-sim table export --in FILE.bin --out FILE.txt` and
// `mitpar-sim table import --in FILE.txt --out FILE.bin`: the learner's binary table
// to and from the Figure 2.5 text. Errors name the file (and the line, for text).

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

namespace mitpar::sim {

void add_table_command(CLI::App& app, int& exit_code);

// 0 on success, 1 with a message on `err` otherwise.
int table_export(const std::string& in, const std::string& out, std::ostream& err);
int table_import(const std::string& in, const std::string& out, std::ostream& err);

}  // namespace mitpar::sim
