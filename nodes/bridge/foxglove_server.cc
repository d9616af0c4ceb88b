// Built as C++17: websocketpp 0.8's headers declare constructors with template arguments
// (basic<concurrency, names>(...)), which C++20 no longer allows.
#include "nodes/bridge/foxglove_server.h"

#include <chrono>
#include <future>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace rdh::nodes::bridge {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr uint8_t kMessageData = 1;      // server binary opcode, and the client's publish opcode
constexpr int kWarning = 1, kError = 2;  // status levels (0: info)
constexpr auto kWarnEvery = std::chrono::seconds(2);

Json ChannelJson(const Channel& c) {
  return {{"id", c.id},
          {"topic", c.topic},
          {"encoding", c.encoding},
          {"schemaName", c.schema_name},
          {"schema", c.schema},
          {"schemaEncoding", c.schema_encoding}};
}

void PutLe(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

}  // namespace

struct FoxgloveServer::Impl {
  struct Client {
    Server::connection_ptr con;
    std::string remote;
    std::map<uint32_t, uint32_t> subscriptions;    // subscription id -> channel
    std::multimap<uint32_t, uint32_t> by_channel;  // channel -> subscription ids (the same)
    std::map<uint32_t, Json> advertised;           // the client's own channels, by its id
    uint64_t sent = 0, dropped = 0, dropped_told = 0;
    Clock::time_point told{};
  };
  struct Kept {
    uint64_t time_ns = 0;
    std::vector<uint8_t> data;
  };

  ServerOptions o;
  Server server;
  std::thread thread;
  uint16_t port = 0;
  mutable std::mutex mu;  // everything below
  std::map<uint32_t, Channel> channels;
  std::map<uint32_t, Kept> kept;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  std::map<uint32_t, size_t> subscribers;  // channel -> subscriptions of every client (> 0)
  uint64_t errors = 0;

  // Every subscription change goes through these two, which keep the indexes in step, so that
  // a sample nobody subscribed to costs one lookup and a subscribed one only its subscriptions.
  void AddSubscription(Client& c, uint32_t id, uint32_t channel) {
    c.subscriptions[id] = channel;
    c.by_channel.emplace(channel, id);
    ++subscribers[channel];
  }
  // Removes subscription `id` of `c`; false if it has none by that id.
  bool RemoveSubscription(Client& c, uint32_t id) {
    const auto it = c.subscriptions.find(id);
    if (it == c.subscriptions.end()) return false;
    const uint32_t channel = it->second;
    c.subscriptions.erase(it);
    auto [first, last] = c.by_channel.equal_range(channel);
    for (; first != last; ++first) {
      if (first->second == id) {
        c.by_channel.erase(first);
        break;
      }
    }
    if (--subscribers[channel] == 0) subscribers.erase(channel);
    return true;
  }
  void RemoveAllSubscriptions(Client& c) {
    while (!c.subscriptions.empty()) RemoveSubscription(c, c.subscriptions.begin()->first);
  }

  void Log(const std::string& line) const {
    if (o.log) o.log(line);
  }

  // Sends `text` to `c` (lock held); false when the connection refused it.
  bool SendText(Client& c, const std::string& text) {
    return !c.con->send(text, websocketpp::frame::opcode::text);
  }
  void Status(Client& c, int level, const std::string& message) {
    SendText(c, Json{{"op", "status"}, {"level", level}, {"message", message}}.dump());
  }
  void ProtocolError(Client& c, const std::string& message) {
    ++errors;
    Log("client " + c.remote + ": " + message);
    Status(c, kError, message);
  }

  // One sample to one subscription, or a drop when the client has too much waiting (lock held).
  void SendSample(Client& c, uint32_t subscription, uint64_t time_ns, const uint8_t* data,
                  size_t size) {
    if (c.con->get_buffered_amount() > o.client_queue_bytes) {
      ++c.dropped;
      const Clock::time_point now = Clock::now();
      if (now - c.told >= kWarnEvery) {
        c.told = now;
        const uint64_t fresh = c.dropped - c.dropped_told;
        c.dropped_told = c.dropped;
        Log("client " + c.remote + ": " + std::to_string(fresh) + " messages dropped (" +
            std::to_string(c.dropped) + " in all): it reads slower than they arrive");
        Status(c, kWarning,
               std::to_string(c.dropped) +
                   " messages dropped so far: this client reads slower than they arrive");
      }
      return;
    }
    std::vector<uint8_t> frame;
    frame.reserve(13 + size);
    frame.push_back(kMessageData);
    PutLe(frame, subscription, 4);
    PutLe(frame, time_ns, 8);
    frame.insert(frame.end(), data, data + size);
    if (!c.con->send(frame.data(), frame.size(), websocketpp::frame::opcode::binary)) ++c.sent;
  }

  void OnOpen(Hdl h) {
    std::lock_guard<std::mutex> lock(mu);
    Client& c = clients[h];
    c.con = server.get_con_from_hdl(h);
    c.remote = c.con->get_remote_endpoint();
    Json capabilities = Json::array();
    if (o.client_publish) capabilities.push_back("clientPublish");
    Json info = {{"op", "serverInfo"},
                 {"name", o.name},
                 {"capabilities", capabilities},
                 {"supportedEncodings", Json::array({"cdr"})},
                 {"metadata", o.metadata},
                 {"sessionId", std::to_string(Clock::now().time_since_epoch().count())}};
    SendText(c, info.dump());
    if (!channels.empty()) {
      Json list = Json::array();
      for (const auto& [id, ch] : channels) list.push_back(ChannelJson(ch));
      SendText(c, Json{{"op", "advertise"}, {"channels", list}}.dump());
    }
    Log("client " + c.remote + " connected (" + std::to_string(clients.size()) + " now)");
  }

  void OnClose(Hdl h) {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    Client& c = it->second;
    Log("client " + c.remote + " left: " + std::to_string(c.sent) + " messages sent, " +
        std::to_string(c.dropped) + " dropped");
    RemoveAllSubscriptions(it->second);
    clients.erase(it);
  }

  void OnMessage(Hdl h, Server::message_ptr msg) {
    std::lock_guard<std::mutex> lock(mu);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    Client& c = it->second;
    const std::string& payload = msg->get_payload();
    if (msg->get_opcode() == websocketpp::frame::opcode::binary) {
      OnBinary(c, payload);
      return;
    }
    Json m;
    try {
      m = Json::parse(payload);
    } catch (const Json::exception& e) {
      ProtocolError(c, std::string("malformed message (not JSON): ") + e.what());
      return;
    }
    std::string op;
    try {
      op = m.at("op").get<std::string>();
      if (op == "subscribe") {
        for (const Json& s : m.at("subscriptions")) Subscribe(c, s.at("id"), s.at("channelId"));
      } else if (op == "unsubscribe") {
        for (const Json& id : m.at("subscriptionIds")) {
          if (!RemoveSubscription(c, id.get<uint32_t>())) {
            ProtocolError(c, "unsubscribe: no subscription " + id.dump());
          }
        }
      } else if (op == "advertise") {
        if (!o.client_publish) {
          ProtocolError(c,
                        "advertise: client publishing is off (the server does not offer "
                        "clientPublish; start it with --client-publish)");
          return;
        }
        for (const Json& ch : m.at("channels")) {
          const std::string encoding = ch.at("encoding").get<std::string>();
          if (encoding != "cdr") {
            ProtocolError(c, "advertise: channel " + ch.at("id").dump() + " has encoding '" +
                                 encoding + "'; this server takes cdr");
            continue;
          }
          ch.at("topic").get<std::string>();
          ch.at("schemaName").get<std::string>();
          c.advertised[ch.at("id").get<uint32_t>()] = ch;
        }
      } else if (op == "unadvertise") {
        for (const Json& id : m.at("channelIds")) c.advertised.erase(id.get<uint32_t>());
      } else {
        ProtocolError(c, "op '" + op + "' is not supported by this server");
      }
    } catch (const Json::exception& e) {
      ProtocolError(c, "malformed " + (op.empty() ? std::string("message") : "'" + op + "'") +
                           ": " + e.what());
    }
  }

  void Subscribe(Client& c, const Json& id_json, const Json& channel_json) {
    const uint32_t id = id_json.get<uint32_t>(), channel = channel_json.get<uint32_t>();
    if (!channels.count(channel)) {
      ProtocolError(c, "subscribe: channel " + std::to_string(channel) + " is not advertised");
      return;
    }
    if (c.subscriptions.count(id)) {
      ProtocolError(c, "subscribe: subscription id " + std::to_string(id) + " is already used");
      return;
    }
    AddSubscription(c, id, channel);
    const auto k = kept.find(channel);
    if (k != kept.end()) {
      SendSample(c, id, k->second.time_ns, k->second.data.data(), k->second.data.size());
    }
  }

  void OnBinary(Client& c, const std::string& payload) {
    if (payload.empty() || static_cast<uint8_t>(payload[0]) != kMessageData) {
      ProtocolError(c, payload.empty()
                           ? std::string("empty binary message")
                           : "binary opcode " + std::to_string(static_cast<uint8_t>(payload[0])) +
                                 " is not supported by this server");
      return;
    }
    if (!o.client_publish) {
      ProtocolError(c, "client publishing is off (start the server with --client-publish)");
      return;
    }
    if (payload.size() < 5) {
      ProtocolError(c, "client message data of " + std::to_string(payload.size()) +
                           " bytes: shorter than its 5-byte header");
      return;
    }
    uint32_t id = 0;
    for (int i = 0; i < 4; ++i)
      id |= static_cast<uint32_t>(static_cast<uint8_t>(payload[1 + i])) << (8 * i);
    const auto ch = c.advertised.find(id);
    if (ch == c.advertised.end()) {
      ProtocolError(c, "client message data on channel " + std::to_string(id) +
                           ", which this client has not advertised");
      return;
    }
    if (!o.on_client_message) return;
    ClientMessage out;
    out.topic = ch->second.at("topic").get<std::string>();
    out.schema_name = ch->second.at("schemaName").get<std::string>();
    out.encoding = ch->second.at("encoding").get<std::string>();
    out.data.assign(payload.begin() + 5, payload.end());
    try {
      o.on_client_message(out);
    } catch (const std::exception& e) {
      ProtocolError(c, "publishing on " + out.topic + ": " + e.what());
    }
  }
};

FoxgloveServer::FoxgloveServer(ServerOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.o = std::move(options);
  Server& srv = s.server;
  srv.clear_access_channels(websocketpp::log::alevel::all);
  srv.clear_error_channels(websocketpp::log::elevel::all);
  srv.init_asio();
  srv.set_reuse_addr(true);
  srv.set_max_message_size(16 << 20);
  srv.set_validate_handler([&s](Hdl h) {
    const Server::connection_ptr con = s.server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    s.Log("refused a connection from " + con->get_remote_endpoint() + ": it did not ask for " +
          kSubprotocol);
    return false;
  });
  srv.set_http_handler([&s](Hdl h) {
    const Server::connection_ptr con = s.server.get_con_from_hdl(h);
    const std::string resource = con->get_resource();
    if (!s.o.page.empty() &&
        (resource == "/" || resource.rfind("/?", 0) == 0 || resource == "/index.html")) {
      con->set_status(websocketpp::http::status_code::ok);
      con->append_header("Content-Type", "text/html; charset=utf-8");
      con->append_header("Cache-Control", "no-store");
      con->set_body(s.o.page);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain");
      con->set_body("not found: " + resource + "\n");
    }
  });
  srv.set_open_handler([&s](Hdl h) { s.OnOpen(h); });
  srv.set_close_handler([&s](Hdl h) { s.OnClose(h); });
  srv.set_fail_handler([&s](Hdl h) { s.OnClose(h); });
  srv.set_message_handler([&s](Hdl h, Server::message_ptr m) { s.OnMessage(h, m); });
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(s.o.address, ec);
  if (ec) throw std::runtime_error("bridge: --address " + s.o.address + ": " + ec.message());
  srv.listen(asio::ip::tcp::endpoint(address, s.o.port), ec);
  if (!ec) srv.start_accept(ec);
  if (ec) {
    throw std::runtime_error("bridge: cannot listen on " + s.o.address + ":" +
                             std::to_string(s.o.port) + ": " + ec.message());
  }
  s.port = srv.get_local_endpoint(ec).port();
  s.thread = std::thread([&srv] { srv.run(); });
}

FoxgloveServer::~FoxgloveServer() {
  Impl& s = *impl_;
  // The acceptor and the connections belong to the server's thread: closed from here, the
  // acceptor raced with that thread re-arming its accept (asio's start_op on a socket being
  // closed, a crash at exit seen once in many runs). So they are closed on that thread.
  std::promise<void> closed;
  asio::post(s.server.get_io_service(), [&s, &closed] {
    asio::error_code ec;
    s.server.stop_listening(ec);
    std::vector<Server::connection_ptr> open;
    {
      std::lock_guard<std::mutex> lock(s.mu);
      for (auto& [h, c] : s.clients) open.push_back(c.con);
    }
    for (const Server::connection_ptr& con : open) {
      con->close(websocketpp::close::status::going_away, "", ec);
    }
    closed.set_value();
  });
  closed.get_future().wait_for(std::chrono::seconds(1));
  // A client that answers the close is gone within moments; a stalled one is not waited for.
  const Clock::time_point until = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < until) {
    {
      std::lock_guard<std::mutex> lock(s.mu);
      if (s.clients.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  s.server.stop();
  s.thread.join();
}

uint16_t FoxgloveServer::port() const { return impl_->port; }

void FoxgloveServer::Advertise(const Channel& channel) {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mu);
  s.channels[channel.id] = channel;
  const std::string text =
      Json{{"op", "advertise"}, {"channels", Json::array({ChannelJson(channel)})}}.dump();
  for (auto& [h, c] : s.clients) s.SendText(c, text);
}

void FoxgloveServer::Unadvertise(uint32_t channel) {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mu);
  if (!s.channels.erase(channel)) return;
  s.kept.erase(channel);
  const std::string text =
      Json{{"op", "unadvertise"}, {"channelIds", Json::array({channel})}}.dump();
  for (auto& [h, c] : s.clients) {
    std::vector<uint32_t> ids;
    auto [first, last] = c.by_channel.equal_range(channel);
    for (; first != last; ++first) ids.push_back(first->second);
    for (const uint32_t id : ids) s.RemoveSubscription(c, id);
    s.SendText(c, text);
  }
}

void FoxgloveServer::Publish(uint32_t channel, uint64_t time_ns, const uint8_t* data, size_t size,
                             bool keep) {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mu);
  if (keep && s.channels.count(channel)) s.kept[channel] = {time_ns, {data, data + size}};
  if (!s.subscribers.count(channel)) return;
  for (auto& [h, c] : s.clients) {
    auto [first, last] = c.by_channel.equal_range(channel);
    for (; first != last; ++first) s.SendSample(c, first->second, time_ns, data, size);
  }
}

bool FoxgloveServer::Subscribed(uint32_t channel) const {
  const Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mu);
  return s.subscribers.count(channel) != 0;
}

std::vector<ClientCounts> FoxgloveServer::Clients() const {
  const Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.mu);
  std::vector<ClientCounts> out;
  for (const auto& [h, c] : s.clients)
    out.push_back({c.remote, c.sent, c.dropped, c.subscriptions.size()});
  return out;
}

uint64_t FoxgloveServer::protocol_errors() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->errors;
}

}  // namespace rdh::nodes::bridge
