#pragma once
// The shared per-test folder (tests/support/temp_dir.h), under this suite's namespace.
#include "support/temp_dir.h"

namespace coif::surfaces::test {
using coif::test::TempDir;
}  // namespace coif::surfaces::test
