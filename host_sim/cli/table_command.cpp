#include "host_sim/cli/table_command.hpp"

#include <iostream>

#include "host_sim/series/table_files.hpp"

namespace mitpar::sim {

int table_export(const std::string& in, const std::string& out, std::ostream& err) {
    try {
        const std::string text = series::binary_to_text(series::read_file_bytes(in), in);
        series::write_file_bytes(out, text.data(), text.size());
    } catch (const series::TableFileError& e) {
        err << "mitpar-sim table export: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

int table_import(const std::string& in, const std::string& out, std::ostream& err) {
    try {
        const std::vector<std::uint8_t> text = series::read_file_bytes(in);
        const std::vector<std::uint8_t> binary =
            series::text_to_binary(std::string(text.begin(), text.end()), in);
        series::write_file_bytes(out, binary.data(), binary.size());
    } catch (const series::TableFileError& e) {
        err << "mitpar-sim table import: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

void add_table_command(CLI::App& app, int& exit_code) {
    auto* table =
        app.add_subcommand("table", "Convert a learned table: binary <-> Figure 2.5 text");
    table->require_subcommand(1);
    struct Files {
        std::string in;
        std::string out;
    };
    const auto add = [&](const char* name, const char* help,
                         int (*convert)(const std::string&, const std::string&, std::ostream&)) {
        auto* cmd = table->add_subcommand(name, help);
        auto files = std::make_shared<Files>();
        cmd->add_option("--in", files->in, "Input file")->required()->check(CLI::ExistingFile);
        cmd->add_option("--out", files->out, "Output file (overwritten)")->required();
        cmd->callback([files, convert, &exit_code] {
            exit_code = convert(files->in, files->out, std::cerr);
        });
    };
    add("export", "Binary table (FILE.bin) to Figure 2.5 text (FILE.txt)", table_export);
    add("import", "Figure 2.5 text (FILE.txt) to the binary table (FILE.bin)", table_import);
}

}  // namespace mitpar::sim
