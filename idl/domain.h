// Participants on a DDS domain, internal to idl/. Every participant guidefleet creates goes through
// CreateParticipant, so every one is on a domain created with the options' configuration: the
// built-in loopback-only one (LoopbackConfigXml) unless a configuration file is given. A domain is
// created once per process and id and shared by every participant on it; it is deleted with the
// last of them.
#pragma once

#include <cstdint>

#include <dds/dds.h>

#include <core/status.h>
#include <idl/transport.h>

namespace gf::idl {

core::Result<dds_entity_t> CreateParticipant(const DdsOptions& options);
// Deletes the participant (and its topics, readers, writers, conditions) and releases the domain.
void DeleteParticipant(dds_entity_t participant, uint32_t domain_id);

// Readers matched by `writer` now, and waiting (bounded) until at least `count` are.
int MatchedReaders(dds_entity_t writer);
bool WaitForMatchedReaders(dds_entity_t writer, int count, double timeout_s);

}  // namespace gf::idl
