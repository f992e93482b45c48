// Topic<T>: one mesh topic of type T in a participant, named and typed by TopicTraits<T>.
#pragma once

#include <string>

#include "idl/runtime/dds_error.h"
#include "idl/runtime/entity.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/topic_traits.h"

namespace pmesh {

template <typename T>
class Topic {
 public:
  using Traits = TopicTraits<T>;

  explicit Topic(Participant& participant)
      : participant_(participant),
        qos_(participant.qos_for(Traits::name, Traits::qos_kind, Traits::nominal_period)) {
    const std::string name(Traits::name);
    // The topic carries the profile too: readers and writers created with default QoS would
    // inherit it.
    auto qos = make_dds_qos(qos_);
    topic_ = Entity(check_dds(dds_create_topic(participant.handle(), Traits::descriptor(),
                                               name.c_str(), qos.get(), nullptr),
                              "creating topic " + name));
  }

  dds_entity_t handle() const { return topic_.get(); }
  Participant& participant() const { return participant_; }
  static constexpr std::string_view name() { return Traits::name; }
  // The QoS this topic's readers and writers use in this process.
  const QosSettings& qos() const { return qos_; }

 private:
  Participant& participant_;
  QosSettings qos_;
  Entity topic_;
};

}  // namespace pmesh
