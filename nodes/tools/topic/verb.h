#pragma once
// One rdh_topic verb (or family of verbs: node, bag, interface): its subcommand with its own
// options, and what it does. topic_main.cc holds the table of them. The machinery they share
// (discovery, topic names, readers, the take loop, the measurement windows) is in nodes/inspect/.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/inspect/discovery.h"
#include "nodes/inspect/select.h"
#include "nodes/inspect/subscribe.h"
#include "nodes/inspect/window.h"

namespace rdh::nodes::topic {

class Verb {
 public:
  virtual ~Verb() = default;
  // Adds the subcommand under `app` and returns it: main runs the verb whose subcommand parsed.
  virtual CLI::App* Add(CLI::App& app) = 0;
  // Checks what was given before any DDS entity exists (InputError on a mistake).
  virtual void Prepare() {}
  // False where the verb parsed reads only a file or compiled-in data: no participant is made.
  virtual bool UsesDds() const { return true; }
  // Runs it; `p` is null when UsesDds() is false.
  virtual int Run(dds::Participant* p) = 0;
};

// The verbs, one file each (info.cc holds info, type and find; rate.cc hz, bw and delay).
std::unique_ptr<Verb> MakeList();
std::unique_ptr<Verb> MakeInfo();
std::unique_ptr<Verb> MakeType();
std::unique_ptr<Verb> MakeFind();
std::unique_ptr<Verb> MakeEcho();
std::unique_ptr<Verb> MakeRate(inspect::Measure measure);  // hz, bw, delay
std::unique_ptr<Verb> MakePub();
std::unique_ptr<Verb> MakeNode();
std::unique_ptr<Verb> MakeInterface();
std::unique_ptr<Verb> MakeBag();
std::unique_ptr<Verb> MakeBridge();

// The options of every verb that discovers the domain: --wait and --ros2.
struct Discovering {
  double wait = 1.5;  // [s]
  bool ros2 = false;  // print ROS 2 names and types
  std::string TopicName(const std::string& dds) const;
  std::string TypeName(const std::string& dds) const;
};
void AddDiscovering(CLI::App* app, Discovering& d);

// The topic argument of a verb that names one.
void AddTopic(CLI::App* app, std::string& topic);

// The options of the verbs that read a topic (echo, hz, bw, delay): its name, --duration and
// --qos-reliability.
struct Reading {
  std::string topic;
  double duration = 0;  // [s] 0: until Ctrl-C
  std::string reliability;
};
void AddReading(CLI::App* app, Reading& r);

// A reader on the topic `r` names, once a writer of it is discovered; InputError when none is
// within the wait. `raw`: the bytes even of the project's types.
inspect::Subscription SubscribeTo(dds::Participant& p, const Reading& r, const Discovering& d,
                                  bool raw);

}  // namespace rdh::nodes::topic
