#include "nondeterministic/certificate_io.h"

#include <stdexcept>

#include "nondeterministic/json_fields.h"

namespace packbot::nondeterministic {

using internal::Json;

std::string NdopCertificateToJson(const NdopCertificateFile& file) {
  Json j;
  j["format"] = "ndop-certificate/1";
  j["container"] = internal::ContainerToJson(file.container);
  j["items"] = file.items;
  j["options"] = Json::parse(SolverSettingsToJson(file.settings));
  j["plans"] = Json::array();
  for (const auto& plan : file.certificate.plans) j["plans"].push_back(internal::PlanToJsonValue(plan));
  j["cdgs"] = Json::array();
  for (const auto& g : file.certificate.cdgs) j["cdgs"].push_back(internal::CdgToJson(g, file.items));
  j["stats"] = internal::StatsToJson(file.stats);
  return j.dump(1) + "\n";
}

NdopCertificateFile ParseNdopCertificate(const std::string& text, const std::string& source) {
  const Json j = internal::ParseText(text, source);
  const std::string format = internal::StringField(j, "format", source, "");
  if (format != "ndop-certificate/1") {
    internal::Bad(source, "format", "is '" + format + "', expected \"ndop-certificate/1\"");
  }
  NdopCertificateFile file;
  file.container = internal::ContainerFromJson(internal::Field(j, "container", source, ""), source, "container");
  file.items = internal::IdsFromJson(internal::Field(j, "items", source, ""), source, "items");
  file.settings = ParseSolverSettings(internal::Field(j, "options", source, "").dump(), source + ": options");
  const Json& plans = internal::ArrayField(j, "plans", source, "");
  const Json& cdgs = internal::ArrayField(j, "cdgs", source, "");
  if (plans.empty()) internal::Bad(source, "plans", "must hold at least one plan");
  if (plans.size() != cdgs.size()) internal::Bad(source, "cdgs", "must hold one edge list per plan");
  for (size_t p = 0; p < plans.size(); ++p) {
    file.certificate.plans.push_back(internal::PlanFromJsonValue(plans[p], source, "plans[" + std::to_string(p) + "]"));
    file.certificate.cdgs.push_back(internal::CdgFromJson(cdgs[p], file.items, source, "cdgs[" + std::to_string(p) + "]"));
  }
  internal::CheckPlansMatch(file.certificate.plans, file.items, file.container, source);
  file.stats = internal::StatsFromJson(j, source);
  return file;
}

NdopCertificateFile LoadNdopCertificate(const std::string& path) {
  return ParseNdopCertificate(internal::ReadFile(path, "NDOP certificate"), path);
}

void SaveNdopCertificate(const NdopCertificateFile& file, const std::string& path) {
  internal::WriteFile(path, NdopCertificateToJson(file), "NDOP certificate");
}

}  // namespace packbot::nondeterministic
