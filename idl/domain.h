// Participants on a DDS domain, internal to idl/. Every participant guidefleet creates goes through
// CreateParticipant, so every one is on a domain created with the options' configuration: the
// built-in loopback-only one (LoopbackConfigXml) unless a configuration file is given. A domain is
// created once per process and id and shared by every participant on it; it is deleted with the
// last of them.
#pragma once

#include <cstdint>

#include <dds/dds.h>

#include <core/status.h>
#include <idl/dds_bus.h>

namespace gf::idl {

// With options.security enabled, the participant is secured (DDS Security's authentication,
// access control and cryptography plugins, configured through its QoS) and creation fails, with
// a readable reason, when a file is missing or the plugins refuse it.
core::Result<dds_entity_t> CreateParticipant(const DdsOptions& options);
// Deletes the participant (and its topics, readers, writers, conditions) and releases the domain.
void DeleteParticipant(dds_entity_t participant, uint32_t domain_id);

// Takes every sample waiting on `reader`, in loaned batches, calling each(sample, info) with the
// sample as the reader's C type `C`; the loan is returned after each batch.
template <typename C, typename Each>
void TakeEach(dds_entity_t reader, Each&& each) {
  constexpr int kBatch = 16;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  while (true) {
    const int n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    // The loan goes back however `each` leaves, a throw included (the caller's top level counts
    // it; the rest of the batch is dropped with it).
    struct Loan {
      dds_entity_t reader;
      void** samples;
      int n;
      ~Loan() { dds_return_loan(reader, samples, n); }
    } loan{reader, samples, n};
    for (int i = 0; i < n; ++i) each(*static_cast<const C*>(samples[i]), infos[i]);
    if (n < kBatch) return;
  }
}

// Readers matched by `writer` now, and waiting (bounded) until at least `count` are.
int MatchedReaders(dds_entity_t writer);
bool WaitForMatchedReaders(dds_entity_t writer, int count, double timeout_s);

}  // namespace gf::idl
