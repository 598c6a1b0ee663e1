// ExclusiveDomain: a DDS domain id no other test process on this machine is using, so that tests
// running in parallel never hear each other. It holds an advisory lock on
// /tmp/guidefleet-test-domain-N.lock for the rest of the process's life.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace gf::testing {

// The search starts at a place given by the process id, so that a test rarely gets the domain the
// test before it just released: that one's killed orchestrator may leave workers that take a
// moment to go, still announcing themselves there.
inline uint32_t ExclusiveDomain() {
  const uint32_t start = static_cast<uint32_t>(getpid()) % 190;
  for (uint32_t k = 0; k < 190; ++k) {
    const uint32_t domain = 10 + (start + k) % 190;
    const std::string path = "/tmp/guidefleet-test-domain-" + std::to_string(domain) + ".lock";
    const int fd = open(path.c_str(), O_CREAT | O_RDWR, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0)
      return domain;  // the descriptor stays open: the lock holds
    close(fd);
  }
  std::abort();
}

}  // namespace gf::testing
