// mitpar-load: download an S-record image to a board's ROM monitor over a serial port.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

#include "toolchain/mitpar_load/download_session.hpp"
#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/mitpar_load/monitor_dialogue.hpp"
#include "toolchain/mitpar_load/serial_port.hpp"
#include "toolchain/srec/reader.hpp"
#include "toolchain/srec/srec_error.hpp"

int main(int argc, char** argv) {
    using namespace mitpar;
    CLI::App app{"Download an S-record image to a board's ROM monitor over a serial port"};
    std::string image_path;
    std::string port;
    std::string monitor_file;
    load::SerialSettings serial;
    int timeout_ms = 2000;
    bool go = false;
    const std::map<std::string, load::Parity> parities = {
        {"none", load::Parity::kNone}, {"even", load::Parity::kEven}, {"odd", load::Parity::kOdd}};
    const std::map<std::string, load::FlowControl> flows = {
        {"none", load::FlowControl::kNone},
        {"rts-cts", load::FlowControl::kRtsCts},
        {"xon-xoff", load::FlowControl::kXonXoff}};

    app.add_option("image", image_path, "S-record image (.srec/.s19/.s28/.s37)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--port", port, "serial device, e.g. /dev/ttyS0")->required();
    app.add_option("--baud", serial.baud, "baud rate")->capture_default_str();
    app.add_option("--data-bits", serial.data_bits, "7 or 8")
        ->check(CLI::IsMember({7u, 8u}))
        ->capture_default_str();
    app.add_option("--parity", serial.parity, "none|even|odd")
        ->transform(CLI::CheckedTransformer(parities).description(""))
        ->default_str("none");
    app.add_option("--flow", serial.flow, "none|rts-cts|xon-xoff")
        ->transform(CLI::CheckedTransformer(flows).description(""))
        ->default_str("none");
    app.add_option("--monitor", monitor_file,
                   "TOML monitor dialogue table (default: Motorola Bug LO/G; see "
                   "toolchain/mitpar_load/monitors/motorola_bug.toml)")
        ->check(CLI::ExistingFile);
    app.add_option("--timeout-ms", timeout_ms, "how long the monitor may stay silent")
        ->check(CLI::Range(1, 600000))
        ->capture_default_str();
    app.add_flag("--go", go, "start the image after a good download");
    CLI11_PARSE(app, argc, argv);

    try {
        const srec::SrecFile file = srec::read_records_file(image_path);
        const srec::Image image = srec::build_image(file);  // overlaps, structure: refuse early
        const load::MonitorDialogue dialogue =
            monitor_file.empty() ? load::MonitorDialogue{} : load::load_dialogue(monitor_file);
        std::cerr << fmt::format("mitpar-load: {}: {} records, {} bytes in {} chunks, monitor {}\n",
                                 image_path, file.records.size(), image.size_bytes(),
                                 image.chunk_count(), dialogue.name);

        load::SerialPort serial_port(port, serial);
        load::PollWaiter waiter;
        const std::chrono::milliseconds timeout{timeout_ms};
        load::Link link(serial_port.fd(), waiter, timeout);
        load::DownloadSession session(link, dialogue, {timeout, go}, std::cerr);
        const load::LoadSummary summary = session.run(file);
        std::cerr << fmt::format("mitpar-load: loaded {} records, {} bytes", summary.records,
                                 summary.data_bytes);
        if (summary.started_at)
            std::cerr << fmt::format(", started at 0x{:X}", *summary.started_at);
        std::cerr << "\n";
        return 0;
    } catch (const srec::SrecError& error) {
        std::cerr << "mitpar-load: " << error.what() << "\n";
        return 2;
    } catch (const load::LoadError& error) {
        std::cerr << "\nmitpar-load: " << error.what() << "\n";
        return 1;
    } catch (const std::exception& error) {
        std::cerr << "mitpar-load: " << error.what() << "\n";
        return 1;
    }
}
