// Fuzz targets of the nondeterministic solution files (PB_FUZZ_PARSER, set per target in
// BUILD): NDOP certificates and QOP policies. Only the documented std::invalid_argument may
// escape the parser; an accepted file must serialise again and parse back.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "nondeterministic/certificate_io.h"
#include "nondeterministic/policy_io.h"

#define PB_CERTIFICATE 1
#define PB_POLICY 2

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace packbot::nondeterministic;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if PB_FUZZ_PARSER == PB_CERTIFICATE
    (void)ParseNdopCertificate(NdopCertificateToJson(ParseNdopCertificate(text, "fuzz.json")), "again.json");
#elif PB_FUZZ_PARSER == PB_POLICY
    (void)ParseQopPolicy(QopPolicyToJson(ParseQopPolicy(text, "fuzz.json")), "again.json");
#else
#error "PB_FUZZ_PARSER must be PB_CERTIFICATE or PB_POLICY"
#endif
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
