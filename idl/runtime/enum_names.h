// The IDL name of every value of every topic enum, written once: JSON (pmesh-topic), logs and
// the adapters all take the names from here, so a value added to an .idl file is one line here.
#pragma once

#include <span>
#include <string_view>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "ServiceStatus.h"
#include "StereoFrame.h"
#include "common.h"

namespace pmesh {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

#define PMESH_ENUM_VALUE(name) \
  { pmesh_##name, #name }

inline constexpr EnumName<pmesh_InputSource> kInputSourceNames[] = {
    PMESH_ENUM_VALUE(SOURCE_NONE), PMESH_ENUM_VALUE(SOURCE_SONAR), PMESH_ENUM_VALUE(SOURCE_STEREO)};
inline constexpr EnumName<pmesh_ControllerMode> kControllerModeNames[] = {
    PMESH_ENUM_VALUE(MODE_NORMAL), PMESH_ENUM_VALUE(MODE_DEGRADED), PMESH_ENUM_VALUE(MODE_STOPPED),
    PMESH_ENUM_VALUE(MODE_EMERGENCY)};
inline constexpr EnumName<pmesh_LinkStatus> kLinkStatusNames[] = {
    PMESH_ENUM_VALUE(LINK_DISCONNECTED), PMESH_ENUM_VALUE(LINK_CONNECTING),
    PMESH_ENUM_VALUE(LINK_CONNECTED), PMESH_ENUM_VALUE(LINK_RECONNECTING)};
inline constexpr EnumName<pmesh_ServiceState> kServiceStateNames[] = {
    PMESH_ENUM_VALUE(SERVICE_STARTING), PMESH_ENUM_VALUE(SERVICE_RUNNING),
    PMESH_ENUM_VALUE(SERVICE_DEGRADED), PMESH_ENUM_VALUE(SERVICE_STOPPING),
    PMESH_ENUM_VALUE(SERVICE_STOPPED)};
inline constexpr EnumName<pmesh_PixelEncoding> kPixelEncodingNames[] = {
    PMESH_ENUM_VALUE(MONO8), PMESH_ENUM_VALUE(BGR8), PMESH_ENUM_VALUE(JPEG), PMESH_ENUM_VALUE(PNG)};

#undef PMESH_ENUM_VALUE

constexpr std::span<const EnumName<pmesh_InputSource>> enum_names(pmesh_InputSource) {
  return kInputSourceNames;
}
constexpr std::span<const EnumName<pmesh_ControllerMode>> enum_names(pmesh_ControllerMode) {
  return kControllerModeNames;
}
constexpr std::span<const EnumName<pmesh_LinkStatus>> enum_names(pmesh_LinkStatus) {
  return kLinkStatusNames;
}
constexpr std::span<const EnumName<pmesh_ServiceState>> enum_names(pmesh_ServiceState) {
  return kServiceStateNames;
}
constexpr std::span<const EnumName<pmesh_PixelEncoding>> enum_names(pmesh_PixelEncoding) {
  return kPixelEncodingNames;
}

// The IDL name of `value` ("LINK_CONNECTED"), or "?" for a value outside the enum (a newer peer).
template <typename E>
constexpr std::string_view enum_name(E value) {
  for (const auto& e : enum_names(value))
    if (e.value == value) return e.name;
  return "?";
}

}  // namespace pmesh
