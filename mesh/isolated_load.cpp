// SPDX-License-Identifier: MIT
#include "mesh/isolated_load.h"

#include "core/error.h"
#include "mesh/checked_size.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace relief::mesh {

namespace {

constexpr char kMagic[8] = {'R', 'L', 'M', 'E', 'S', 'H', '1', '\n'};

void put_u64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }
void put_string(std::string& out, const std::string& s) {
    put_u64(out, s.size());
    out += s;
}

class Reader {
public:
    explicit Reader(const std::string& bytes) : bytes_(bytes) {}
    const char* take(size_t n) {
        if (!range_fits(at_, n, bytes_.size())) throw Error("mesh loader: truncated reply");
        const char* p = bytes_.data() + at_;
        at_ += n;
        return p;
    }
    std::uint64_t u64() {
        std::uint64_t v;
        std::memcpy(&v, take(8), 8);
        return v;
    }
    std::string string() {
        const std::uint64_t n = u64();
        return std::string(take(size_t(n)), size_t(n));
    }
    template <typename T>
    void array(std::vector<T>& out) {
        const std::uint64_t n = u64();
        const std::optional<size_t> bytes = checked_mul(size_t(n), sizeof(T));
        if (!bytes) throw Error("mesh loader: truncated reply");
        const char* p = take(*bytes);
        out.resize(size_t(n));
        if (n) std::memcpy(out.data(), p, *bytes);
    }
    bool done() const { return at_ == bytes_.size(); }

private:
    const std::string& bytes_;
    size_t at_ = 0;
};

bool write_all(int fd, const char* p, size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w;
        n -= size_t(w);
    }
    return true;
}

}  // namespace

std::string encode_loaded_mesh(const LoadedMesh& loaded) {
    std::string out(kMagic, sizeof kMagic);
    const MeshReport& r = loaded.report;
    const Mesh& m = loaded.mesh;
    put_string(out, r.format);
    for (std::uint64_t v : {std::uint64_t(r.source_meshes), std::uint64_t(r.triangles), std::uint64_t(r.vertices),
                            std::uint64_t(r.dropped_primitives)})
        put_u64(out, v);
    out += char(r.had_normals);
    out += char(r.had_uvs);
    out += char(r.had_tangents);
    put_string(out, m.name);
    out += char(m.has_normals);
    out += char(m.has_uvs);
    out += char(m.has_tangents);
    put_u64(out, m.vertices.size());
    out.append(reinterpret_cast<const char*>(m.vertices.data()), m.vertices.size() * sizeof(Vertex));
    put_u64(out, m.indices.size());
    out.append(reinterpret_cast<const char*>(m.indices.data()), m.indices.size() * sizeof(std::uint32_t));
    return out;
}

LoadedMesh decode_loaded_mesh(const std::string& bytes) {
    Reader in(bytes);
    if (std::memcmp(in.take(sizeof kMagic), kMagic, sizeof kMagic) != 0) throw Error("mesh loader: not a mesh reply");
    LoadedMesh loaded;
    MeshReport& r = loaded.report;
    Mesh& m = loaded.mesh;
    r.format = in.string();
    r.source_meshes = size_t(in.u64());
    r.triangles = size_t(in.u64());
    r.vertices = size_t(in.u64());
    r.dropped_primitives = size_t(in.u64());
    r.had_normals = *in.take(1) != 0;
    r.had_uvs = *in.take(1) != 0;
    r.had_tangents = *in.take(1) != 0;
    m.name = in.string();
    m.has_normals = *in.take(1) != 0;
    m.has_uvs = *in.take(1) != 0;
    m.has_tangents = *in.take(1) != 0;
    in.array(m.vertices);
    in.array(m.indices);
    if (!in.done()) throw Error("mesh loader: trailing bytes in the reply");
    for (const std::uint32_t i : m.indices)
        if (i >= m.vertices.size()) throw Error("mesh loader: index out of range in the reply");
    return loaded;
}

int run_mesh_loader_child(const std::vector<std::string>& args) {
    if (args.empty() || args.size() > 2 || (args.size() == 2 && args[1] != "--allow-outside-files")) {
        std::fprintf(stderr, "usage: relief %s PATH [--allow-outside-files]\n", kMeshLoaderArgument);
        return 2;
    }
    MeshLoadOptions options;
    options.allow_files_outside_folder = args.size() == 2;
    std::string reply;
    int code = 0;
    try {
        reply = encode_loaded_mesh(load_mesh(args[0], options));
    } catch (const std::exception& e) {
        reply = e.what();  // the error line; the exit code tells the parent which it is
        code = 1;
    }
    return write_all(STDOUT_FILENO, reply.data(), reply.size()) ? code : 3;
}

LoadedMesh load_mesh_isolated(const std::string& path, const MeshLoadOptions& options, const std::string& loader_executable) {
    if (loader_executable.empty()) return load_mesh(path, options);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw file_error(path, std::string("cannot start the loader: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    std::vector<std::string> args = {loader_executable, kMeshLoaderArgument, path};
    if (options.allow_files_outside_folder) args.push_back("--allow-outside-files");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, loader_executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (spawned != 0) {
        ::close(fds[0]);
        throw file_error(path, "cannot start the loader " + loader_executable + ": " + std::strerror(spawned));
    }
    std::string reply;
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        reply.append(buf, size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char* name = sigabbrev_np(sig);
        throw file_error(path, "the loader crashed on this file (signal " + std::to_string(sig) + ", SIG" +
                                   (name ? name : "?") + "): corrupt or unsupported");
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 1) {
        const size_t nl = reply.find('\n');
        throw Error(reply.substr(0, nl).empty() ? path + ": could not be loaded" : reply.substr(0, nl));
    }
    if (code != 0) throw file_error(path, "the loader failed (exit code " + std::to_string(code) + ")");
    try {
        return decode_loaded_mesh(reply);
    } catch (const Error& e) {
        throw file_error(path, e.what());
    }
}

}  // namespace relief::mesh
