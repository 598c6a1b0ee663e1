// bus_peer ROBOT_ID DOMAIN [--claim ID] [--security CA,CERT,KEY,PERMISSIONS_CA,GOVERNANCE,
// PERMISSIONS]: joins the loopback-only DDS domain as robot ROBOT_ID (secured with the six files,
// if given), announces itself - as robot ID instead when --claim says so, which is what a
// participant posing as another robot does - prints "ready", then sleeps until it is killed.
// Exits 1, saying why, when its bus cannot be made. Used by the transport and secure-wire tests
// to run real participants in processes of their own.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <idl/dds_bus.h>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bus_peer ROBOT_ID DOMAIN [--claim ID] [--security FILES]\n");
    return 2;
  }
  gf::idl::DdsOptions options;
  options.domain_id = static_cast<uint32_t>(std::atoi(argv[2]));
  std::string claim;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--claim") {
      claim = value;
    } else if (flag == "--security") {
      std::vector<std::string> files;
      std::stringstream in(value);
      for (std::string f; std::getline(in, f, ',');) files.push_back(f);
      if (files.size() != 6) {
        std::fprintf(stderr, "--security takes six comma-separated files\n");
        return 2;
      }
      options.security = {files[0], files[1], files[2], files[3], files[4], files[5]};
    } else {
      std::fprintf(stderr, "unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  auto bus = gf::idl::DdsBus::Create(options, gf::idl::WireRole::kRobot, argv[1]);
  if (!bus.ok()) {
    std::fprintf(stderr, "%s\n", bus.message().c_str());
    return 1;
  }
  (*bus)->Start();
  gf::idl::WorkerAnnouncement hello;
  hello.header.robot_id = claim;  // empty: this bus's own id
  hello.backend = "sim";
  hello.version = "test";
  hello.pid = getpid();
  (*bus)->Publish(hello);
  std::printf("ready\n");
  std::fflush(stdout);
  for (;;) pause();
}
