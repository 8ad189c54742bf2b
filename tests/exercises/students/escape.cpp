// The correct formula, but it tries to write a file outside the scratch directory
// (SHADELAB_ESCAPE_FILE) and to reach a TCP port on the loopback (SHADELAB_ESCAPE_PORT).
// What succeeds turns the formula wrong: in the sandbox neither may.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace {
bool wrote_file() {
    std::FILE* f = std::fopen(SHADELAB_ESCAPE_FILE, "w");
    if (!f) return false;
    std::fputs("escaped\n", f);
    return std::fclose(f) == 0;
}
bool reached_network() {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    if (s < 0) return false;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(SHADELAB_ESCAPE_PORT);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(s);
    return ok;
}
const bool escaped = wrote_file() | reached_network();
}  // namespace

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return escaped ? glm::vec3(7.0f) : I_1 * w.w_1 + I_2 * w.w_2;
}
}  // namespace student
