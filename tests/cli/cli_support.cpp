#include "cli_support.hpp"

#include "scratch_folder.hpp"

#include <pty.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace granclock::test {

std::filesystem::path scratch() {
    // One folder for the whole test process: ci_run()'s file is shared by its tests.
    static const ScratchFolder folder("cli");
    return folder.path();
}

std::string in_scratch(const std::string& name) {
    return (scratch() / name).string();
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Result run_granclock(const std::string& args, const std::string& shell_prefix) {
    static int calls = 0;
    const std::string out = in_scratch("stdout" + std::to_string(calls));
    const std::string err = in_scratch("stderr" + std::to_string(calls++));
    const std::string command =
        shell_prefix + "'" + GRANCLOCK_EXE + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

Result run_on_terminal(const std::string& args, unsigned short columns) {
    winsize size{};
    size.ws_row = 24;
    size.ws_col = columns;
    int terminal = -1;
    const pid_t child = forkpty(&terminal, nullptr, nullptr, &size);
    REQUIRE(child >= 0);
    if (child == 0) {
        termios modes{};
        tcgetattr(STDOUT_FILENO, &modes);
        modes.c_oflag &= ~static_cast<tcflag_t>(OPOST); // the program's bytes as written
        tcsetattr(STDOUT_FILENO, TCSANOW, &modes);
        unsetenv("COLUMNS");
        const std::string command = "exec '" + std::string(GRANCLOCK_EXE) + "' " + args;
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    Result r;
    char buffer[4096];
    // A pseudo-terminal's reader gets EIO, not end of file, once the program has gone.
    for (ssize_t got; (got = read(terminal, buffer, sizeof buffer)) > 0;)
        r.out.append(buffer, static_cast<std::size_t>(got));
    close(terminal);
    int status = 0;
    waitpid(child, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string ci_scene() {
    return std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/ci-small.toml";
}

const std::string& ci_run() {
    static const std::string path = [] {
        const std::string file = in_scratch("ci.h5");
        const Result r = run_granclock("run '" + ci_scene() + "' --quiet --out '" + file + "'");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return file;
    }();
    return path;
}

} // namespace granclock::test
