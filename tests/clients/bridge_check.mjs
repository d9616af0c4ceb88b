// Connects to rdh_topic bridge as Foxglove does: @foxglove/ws-protocol's client over `ws`, asking
// for foxglove.websocket.v1, every advertised channel subscribed and each sample decoded by field
// name with Foxglove's ROS 2 deserializer from the schema the channel carries.
//   node bridge_check.mjs URL watch SECONDS NS AGENTS ENTITIES
//     prints "channel TOPIC TYPE COUNT DECODED" per channel and "ok: ..." / "FAIL: ..." lines for
//     what it checks against the run: the world state's steps advance and it has ENTITIES
//     entities; each agent's observation and action name that agent; the scene of a world state
//     has one disk per entity at the entity's place and radius; the learner's status names it.
//   node bridge_check.mjs URL read SECONDS
//     subscribes to everything and reads it for SECONDS; prints "received N".
//   node bridge_check.mjs URL stall SECONDS
//     subscribes to everything, then stops reading for SECONDS (its socket paused, as a stalled
//     browser tab), then reads again for 2 s; prints "received N" and the status warnings it got.
//   node bridge_check.mjs URL malformed
//     sends messages the protocol does not allow, one at a time, and checks that each gets a
//     status error and that the connection still serves a subscription afterwards; also that a
//     connection asking for no subprotocol is refused.
//   node bridge_check.mjs URL publish TOPIC
//     with the bridge's clientPublish on: advertises TOPIC as rdhnet_msgs/msg/Action and publishes
//     an action of agent 5 (force 0.5, -0.25) on it, encoded by Foxglove's ROS 2 serializer, 10
//     times a second for 5 s.
//   node bridge_check.mjs URL latency SECONDS TOPIC
//     prints the percentiles of (arrival - the bridge's receive stamp) for TOPIC's samples, in ms.
// Exits 1 when a check fails.
import protocol from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = protocol;

const [url, mode, ...args] = process.argv.slice(2);
let failures = 0;
const check = (what, ok) => {
  console.log(`${ok ? "ok" : "FAIL"}: ${what}`);
  if (!ok) failures++;
};
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const nowNs = () => BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e6));

function connect() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const state = { ws, client, info: null, channels: new Map(), statuses: [], errors: [] };
  client.on("serverInfo", (i) => (state.info = i));
  client.on("advertise", (chs) => chs.forEach((c) => state.channels.set(c.id, c)));
  client.on("unadvertise", (ids) => ids.forEach((id) => state.channels.delete(id)));
  client.on("status", (s) => state.statuses.push(s));
  client.on("error", (e) => state.errors.push(e.message ?? String(e)));
  state.opened = new Promise((resolve, reject) => {
    client.on("open", resolve);
    ws.on("error", reject);
  });
  return state;
}

function readerFor(channel) {
  if (channel.encoding !== "cdr" || channel.schemaEncoding !== "ros2msg" || !channel.schema) {
    return null;
  }
  return new MessageReader(parse(channel.schema, { ros2: true }));
}

// Subscribes to every channel; returns channel id -> { channel, reader, samples, count, decoded }.
function subscribeAll(state, keep) {
  const subs = new Map();
  const byChannel = new Map();
  for (const ch of state.channels.values()) {
    const s = { channel: ch, reader: readerFor(ch), count: 0, decoded: 0, samples: [] };
    subs.set(state.client.subscribe(ch.id), s);
    byChannel.set(ch.id, s);
  }
  state.client.on("message", ({ subscriptionId, timestamp, data }) => {
    const s = subs.get(subscriptionId);
    if (!s) return;
    s.count++;
    if (!s.reader) return;
    try {
      const m = s.reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
      s.decoded++;
      if (keep(s.channel)) s.samples.push({ m, timestamp });
    } catch (e) {
      state.errors.push(`${s.channel.topic}: ${e.message}`);
    }
  });
  return byChannel;
}

async function watch(seconds, ns, agents, entities) {
  const state = connect();
  await state.opened;
  await sleep(2500);  // the advertisements of every topic the bridge has found
  check(`serverInfo names the server (${state.info?.name})`, state.info?.name === "rdh_topic bridge");
  check("serverInfo offers no client publishing by default",
        state.info && !state.info.capabilities.includes("clientPublish"));
  const topics = new Map([...state.channels.values()].map((c) => [c.topic, c]));
  const want = [`/${ns}/world/state`, `/${ns}/world/scene`, `/${ns}/learner/status`,
                `/${ns}/learner/policy_weights`, `/${ns}/sim/episodes`, `/${ns}/sim/evaluation`];
  for (let i = 0; i < agents; i++) want.push(`/${ns}/agent_${i}/observation`, `/${ns}/agent_${i}/action`);
  for (const t of want) check(`advertised ${t} (${topics.get(t)?.schemaName})`, topics.has(t));
  check("the world state's channel carries its ros2msg schema",
        topics.get(`/${ns}/world/state`)?.schema.startsWith("# The whole world after a step."));
  check("the scene is a visualization_msgs/msg/MarkerArray",
        topics.get(`/${ns}/world/scene`)?.schemaName === "visualization_msgs/msg/MarkerArray");
  const kept = (ch) => !ch.topic.endsWith("policy_weights") && !ch.topic.endsWith("transitions");
  const subs = subscribeAll(state, kept);
  await sleep(seconds * 1000);
  state.client.close();
  for (const s of subs.values()) {
    console.log(`channel ${s.channel.topic} ${s.channel.schemaName} ${s.count} ${s.decoded}`);
  }
  const of = (t) => [...subs.values()].find((s) => s.channel.topic === `/${ns}/${t}`);
  const world = of("world/state");
  check(`world states arrived and decoded (${world?.decoded} of ${world?.count})`,
        world && world.count > 10 && world.decoded === world.count);
  const ws = world?.samples.map((x) => x.m) ?? [];
  const keys = ws.map((m) => m.episode * 1e6 + m.step);
  check("the world state's (episode, step) advances sample to sample",
        keys.length > 10 && keys.every((k, i) => i === 0 || k > keys[i - 1]));
  check(`every world state has the run's ${entities} entities`,
        ws.length > 0 && ws.every((m) => m.entities.length === entities));
  for (let i = 0; i < agents; i++) {
    for (const what of ["observation", "action"]) {
      const s = of(`agent_${i}/${what}`);
      check(`agent_${i}'s ${what}s decode and say agent ${i} (${s?.decoded} samples)`,
            s && s.decoded > 5 && s.samples.every((x) => x.m.agent === i));
    }
  }
  const learner = of("learner/status");
  check("the learner's status decodes and names the learner",
        learner && learner.decoded > 0 && learner.samples.every((x) => x.m.node === "learner"));
  const scene = of("world/scene");
  const byKey = new Map(ws.map((m) => [`${m.episode} ${m.step}`, m]));
  let matched = 0, wrong = 0;
  for (const { m } of scene?.samples ?? []) {
    const text = m.markers.find((k) => k.type === 9)?.text ?? "";
    const at = /episode (\d+) {2}step (\d+)/.exec(text);
    const w = at && byKey.get(`${at[1]} ${at[2]}`);
    if (!w) continue;
    const disks = m.markers.filter((k) => k.type === 3 && k.action === 0);
    const same = m.markers[0].action === 3 && disks.length === w.entities.length &&
        disks.every((d) => {
          const e = w.entities[d.id];
          return e && d.pose.position.x === e.x && d.pose.position.y === e.y &&
                 Math.abs(d.scale.x - 2 * e.radius) < 1e-12 && d.header.frame_id === "world";
        });
    same ? matched++ : wrong++;
  }
  check(`the scene decodes (${scene?.decoded} of ${scene?.count}); ${matched} scenes matched to ` +
        `their world state, each entity a disk at its place and radius (${wrong} did not)`,
        scene && scene.decoded === scene.count && matched > 5 && wrong === 0);
  check(`no client errors (${state.errors.slice(0, 3).join("; ")})`, state.errors.length === 0);
}

async function read(seconds) {
  const state = connect();
  await state.opened;
  await sleep(2000);
  const subs = subscribeAll(state, () => false);
  await sleep(seconds * 1000);
  console.log(`received ${[...subs.values()].reduce((n, s) => n + s.count, 0)}`);
  state.client.close();
}

async function stall(seconds) {
  const state = connect();
  await state.opened;
  await sleep(2000);
  const subs = subscribeAll(state, () => false);
  await sleep(500);
  state.ws._socket.pause();  // reads nothing more: the kernel's buffers fill, then the bridge's
  await sleep(seconds * 1000);
  state.ws._socket.resume();
  await sleep(2000);
  const received = [...subs.values()].reduce((n, s) => n + s.count, 0);
  console.log(`received ${received}`);
  for (const s of state.statuses) console.log(`status ${s.level} ${s.message}`);
  state.client.close();
}

async function malformed() {
  const state = connect();
  await state.opened;
  await sleep(2000);
  const bad = [
    ["text that is not JSON", "this is not json"],
    ["JSON without an op", JSON.stringify({ subscriptions: [] })],
    ["an unknown op", JSON.stringify({ op: "frobnicate" })],
    ["subscribe without subscriptions", JSON.stringify({ op: "subscribe" })],
    ["subscribe with a string id", JSON.stringify({ op: "subscribe", subscriptions: [{ id: "x", channelId: 1 }] })],
    ["subscribe to a channel never advertised", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 7, channelId: 999999 }] })],
    ["unsubscribe from nothing", JSON.stringify({ op: "unsubscribe", subscriptionIds: [12345] })],
    ["advertise with publishing off", JSON.stringify({ op: "advertise", channels: [{ id: 1, topic: "/x", encoding: "cdr", schemaName: "rdhnet_msgs/msg/Action" }] })],
    ["client message data with publishing off", new Uint8Array([1, 1, 0, 0, 0, 0, 1, 0, 0])],
    ["an unknown binary opcode", new Uint8Array([0x7f, 1, 2, 3])],
    ["an empty binary message", new Uint8Array([])],
  ];
  for (const [what, message] of bad) {
    const before = state.statuses.length;
    state.ws.send(message);
    await sleep(150);
    const got = state.statuses.slice(before);
    check(`${what}: one status error (${got.map((s) => s.message).join(" | ")})`,
          got.length === 1 && got[0].level === 2);
  }
  const ch = [...state.channels.values()].find((c) => c.topic.endsWith("/world/state"));
  const counts = new Map();
  state.client.on("message", (m) => counts.set(m.subscriptionId, (counts.get(m.subscriptionId) ?? 0) + 1));
  const count = (id) => counts.get(id) ?? 0;
  let first = -1, second = -1;
  if (ch) {
    first = state.client.subscribe(ch.id);
    await sleep(1500);
  }
  check(`after all of them the connection still serves a subscription (${count(first)} world states)`,
        count(first) > 0);
  // Two subscriptions of one channel each get every sample; after an unsubscribe the other
  // still does and the ended one gets nothing more.
  if (ch) {
    second = state.client.subscribe(ch.id);
    await sleep(1500);
    state.client.unsubscribe(first);
    await sleep(300);  // what was in flight
    const [a, b] = [count(first), count(second)];
    await sleep(1500);
    check(`a second subscription of the channel is served too (${b} world states)`, b > 0);
    check(`an ended subscription gets no more samples (${count(first) - a} after it)`, count(first) === a);
    check(`and the other goes on (${count(second) - b} more)`, count(second) > b);
    state.client.unsubscribe(second);
  }
  state.client.close();
  // A connection that does not ask for the protocol's subprotocol is refused.
  const plain = new WebSocket(url);
  const refused = await new Promise((resolve) => {
    plain.on("open", () => { plain.close(); resolve(false); });
    plain.on("error", () => resolve(true));
  });
  check("a connection asking for no subprotocol is refused", refused);
}

async function publish(topic) {
  const state = connect();
  await state.opened;
  await sleep(500);
  check("serverInfo offers clientPublish", state.info?.capabilities.includes("clientPublish"));
  const definition = "uint32 agent\nuint32 episode\nuint32 step\nuint64 policy_version\nfloat32[2] force\n";
  const writer = new MessageWriter(parse(definition, { ros2: true }));
  const data = writer.writeMessage({ agent: 5, episode: 1, step: 2, policy_version: 3n, force: [0.5, -0.25] });
  const id = state.client.advertise({ topic, encoding: "cdr", schemaName: "rdhnet_msgs/msg/Action" });
  for (let i = 0; i < 50; i++) {
    state.client.sendMessage(id, data);
    await sleep(100);
  }
  check(`no status error (${state.statuses.map((x) => x.message).join(" | ")})`,
        state.statuses.every((x) => x.level !== 2));
  state.client.close();
}

async function latency(seconds, topic) {
  const state = connect();
  await state.opened;
  await sleep(2000);
  const ch = [...state.channels.values()].find((c) => c.topic === topic);
  if (!ch) {
    console.log(`FAIL: ${topic} not advertised`);
    process.exit(1);
  }
  const delays = [];
  const id = state.client.subscribe(ch.id);
  state.client.on("message", (m) => {
    if (m.subscriptionId === id) delays.push(Number(nowNs() - m.timestamp) / 1e6);
  });
  await sleep(seconds * 1000);
  state.client.close();
  delays.sort((a, b) => a - b);
  const q = (p) => delays[Math.min(delays.length - 1, Math.floor(p * delays.length))];
  console.log(`samples ${delays.length} p50 ${q(0.5)?.toFixed(3)} p90 ${q(0.9)?.toFixed(3)} ` +
              `p99 ${q(0.99)?.toFixed(3)} max ${delays.at(-1)?.toFixed(3)} ms`);
}

try {
  if (mode === "watch") await watch(Number(args[0]), args[1], Number(args[2]), Number(args[3]));
  else if (mode === "read") await read(Number(args[0]));
  else if (mode === "stall") await stall(Number(args[0]));
  else if (mode === "malformed") await malformed();
  else if (mode === "publish") await publish(args[0]);
  else if (mode === "latency") await latency(Number(args[0]), args[1]);
  else {
    console.error("usage: node bridge_check.mjs URL watch|read|stall|malformed|publish|latency ...");
    process.exit(2);
  }
} catch (e) {
  console.log(`FAIL: ${e.message}`);
  failures++;
}
process.exit(failures ? 1 : 0);
