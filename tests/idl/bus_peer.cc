// bus_peer ROBOT_ID DOMAIN: announces itself as a worker on the loopback-only DDS domain, prints
// "ready", then sleeps until it is killed. Used by the transport tests to kill a real process.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

#include <idl/dds_bus.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bus_peer ROBOT_ID DOMAIN\n");
    return 2;
  }
  gf::idl::DdsOptions options;
  options.domain_id = static_cast<uint32_t>(std::atoi(argv[2]));
  auto bus = gf::idl::DdsBus::Create(options, argv[1]);
  if (!bus.ok()) {
    std::fprintf(stderr, "%s\n", bus.message().c_str());
    return 1;
  }
  (*bus)->Start();
  gf::idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  hello.version = "test";
  hello.pid = getpid();
  (*bus)->Publish(hello);
  std::printf("ready\n");
  std::fflush(stdout);
  for (;;) pause();
}
