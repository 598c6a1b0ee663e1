"""exclusive_domain(): a DDS domain id no other test process on this machine uses, as
tests/support/dds_domain.h does: an advisory lock on /tmp/guidefleet-test-domain-N.lock, held for
the rest of the process's life."""
import fcntl
import os

_held = []


def exclusive_domain(first=10, last=199):
    # Starting where the process id says: a test rarely gets the domain the one before it just
    # released (its stopped workers may take a moment to go), as in dds_domain.h.
    count = last - first + 1
    start = os.getpid() % count
    for k in range(count):
        domain = first + (start + k) % count
        f = open(f"/tmp/guidefleet-test-domain-{domain}.lock", "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            _held.append(f)
            return domain
        except OSError:
            f.close()
    raise RuntimeError("no free DDS domain")
