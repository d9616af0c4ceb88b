#pragma once
// A server of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1, the one
// foxglove_bridge serves for ROS 2; Foxglove, Lichtblick and @foxglove/ws-protocol's client
// speak it): channels advertised to every client as they are added and withdrawn as they go,
// each client's subscriptions served with the samples published on them, and a page of its own
// over plain HTTP at "/". It runs on a thread of its own; Advertise, Unadvertise and Publish may
// be called from any thread.
//
// A slow or stalled client never holds a publisher up: a sample is queued for a client only
// while less than `client_queue_bytes` wait to be sent to it, otherwise it is dropped and
// counted (as a best-effort reader drops what it cannot keep), and the client is told with a
// status warning at most every 2 s. A client message the protocol does not allow (malformed JSON,
// an unknown op, a subscription to a channel that is not advertised, publishing when
// `client_publish` is off) gets a status error naming what was wrong; the connection stays up.
//
// Built on websocketpp (Debian's libwebsocketpp-dev, with standalone asio) and nlohmann-json;
// this header does not include them.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rdh::nodes::bridge {

// An advertised channel; `id` is the caller's, unique among the channels advertised.
struct Channel {
  uint32_t id = 0;
  std::string topic;  // as clients see it: the ROS 2 name
  std::string encoding = "cdr";
  std::string schema_name;                  // rdhnet_msgs/msg/WorldState
  std::string schema;                       // its definition
  std::string schema_encoding = "ros2msg";  // of the schema
};

// A message a client published on a channel it advertised (with client_publish on).
struct ClientMessage {
  std::string topic, schema_name, encoding;
  std::vector<uint8_t> data;
};

struct ClientCounts {
  std::string remote;  // address:port
  uint64_t sent = 0, dropped = 0;
  size_t subscriptions = 0;
};

struct ServerOptions {
  std::string address = "127.0.0.1";  // where to listen
  uint16_t port = 8765;               // 0: any free port (port() tells which)
  std::string name = "rdh_topic bridge";
  size_t client_queue_bytes = 8 << 20;          // per client, waiting to be sent
  bool client_publish = false;                  // the clientPublish capability
  std::map<std::string, std::string> metadata;  // serverInfo's
  std::string page;                             // HTML served at / (404 when empty)
  // Called on the server's thread with each message a client publishes.
  std::function<void(const ClientMessage&)> on_client_message;
  // A line about a client: connected, left, dropping, a protocol error.
  std::function<void(const std::string&)> log;
};

class FoxgloveServer {
 public:
  // Listens on options.address:options.port and serves; throws std::runtime_error naming both
  // when it cannot listen.
  explicit FoxgloveServer(ServerOptions options);
  ~FoxgloveServer();  // closes every connection, then stops
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  uint16_t port() const;
  void Advertise(const Channel& channel);  // to every client now, and to each that connects
  void Unadvertise(uint32_t channel);      // ends the channel's subscriptions
  // The sample to every subscription of `channel`, stamped `time_ns` (its receive time, ns since
  // the epoch). `keep`: it is also kept, and a new subscription gets the kept one first (a
  // latched topic's last sample, as a transient-local reader would).
  void Publish(uint32_t channel, uint64_t time_ns, const uint8_t* data, size_t size,
               bool keep = false);
  bool Subscribed(uint32_t channel) const;  // by any client
  std::vector<ClientCounts> Clients() const;
  uint64_t protocol_errors() const;  // status errors sent, over every client

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rdh::nodes::bridge
