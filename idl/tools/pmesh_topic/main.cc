// pmesh-topic: the mesh's topic tool, as ros2 topic is for ROS: list, echo, hz and pub.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "idl/json/json_error.h"
#include "idl/service/shutdown_signal.h"
#include "idl/tools/pmesh_topic/echo_command.h"
#include "idl/tools/pmesh_topic/hz_command.h"
#include "idl/tools/pmesh_topic/list_command.h"
#include "idl/tools/pmesh_topic/pub_command.h"

using namespace pmesh::topic_tool;

int main(int argc, char** argv) {
  pmesh::ShutdownSignal::install();
  ToolContext context;
  CLI::App app{"pmesh-topic: list, echo, measure and publish the mesh's DDS topics"};
  pmesh::add_common_options(app, context.common, "pmesh-topic");
  app.fallthrough();  // the common flags may also follow the command
  app.require_subcommand(1);
  ListOptions list;
  EchoOptions echo;
  HzOptions hz;
  PubOptions pub;
  auto* list_cmd = add_list_command(app, list);
  auto* echo_cmd = add_echo_command(app, echo);
  auto* hz_cmd = add_hz_command(app, hz);
  auto* pub_cmd = add_pub_command(app, pub);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  context.robot_given = app.get_option("--robot")->count() > 0;
  try {
    if (list_cmd->parsed()) return run_list(context, list);
    if (echo_cmd->parsed()) return run_echo(context, echo);
    if (hz_cmd->parsed()) return run_hz(context, hz);
    if (pub_cmd->parsed()) return run_pub(context, pub);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "pmesh-topic: %s\n", e.what());
    return kExitUsage;
  } catch (const pmesh::json::JsonError& e) {
    std::fprintf(stderr, "pmesh-topic: %s\n", e.what());
    return kExitUsage;
  } catch (const std::invalid_argument& e) {  // a bad --qos spec, a bad domain id
    std::fprintf(stderr, "pmesh-topic: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pmesh-topic: %s\n", e.what());
    return kExitFailed;
  }
  return kExitUsage;
}
