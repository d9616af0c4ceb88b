// Opens an MCAP file as Foxglove does: the format's own indexed reader (@mcap/core) from the
// footer and summary, chunks decompressed by Foxglove's zstd and lz4 and their CRCs checked,
// every message read through the chunk and message indexes, and decoded by field name with
// Foxglove's ROS 2 deserializer from the schema the file carries. Prints, one per line:
//   messages N
//   chunks N COMPRESSION...
//   topic TOPIC TYPE COUNT DECODED       (for each channel, in id order)
//   first TOPIC FIELD VALUE              (the top-level scalars of each topic's first message;
//                                         arrays as FIELD.length)
// and exits 1, saying why, when the file does not open through its index or a message does not
// match its index, its statistics or its schema.
//   node mcap_check.mjs FILE
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

const file = process.argv[2];
if (!file) {
  console.error("usage: node mcap_check.mjs FILE");
  process.exit(2);
}
const fail = (why) => {
  console.error(`mcap_check: ${file}: ${why}`);
  process.exit(1);
};
await zstd.isLoaded;
await lz4.isLoaded;
const handle = await open(file, "r");
let reader;
try {
  reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers: {
      zstd: (data, size) => zstd.decompress(data, Number(size)),
      lz4: (data, size) => lz4(data, Number(size)),
    },
  });
} catch (e) {
  fail(`does not open through its summary: ${e.message}`);
}
if (!reader.statistics) fail("no statistics record");
const out = {
  chunks: reader.chunkIndexes.length,
  compressions: [...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))],
  messageCount: Number(reader.statistics.messageCount),
  statisticsChunks: reader.statistics.chunkCount,
  channels: {},
  first: {},
};
const decoders = new Map();
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  out.channels[ch.topic] = {
    type: schema?.name ?? "",
    count: Number(reader.statistics.channelMessageCounts.get(id) ?? 0n),
    read: 0,
    decoded: 0,
  };
  if (schema?.encoding === "ros2msg") {
    const text = new TextDecoder().decode(schema.data);
    decoders.set(id, new MessageReader(parse(text, { ros2: true })));
  }
}
let last = -1n;
let total = 0;
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const ch = reader.channelsById.get(m.channelId);
  if (!ch) fail(`a message on channel ${m.channelId}, which the summary does not list`);
  if (m.logTime < last) fail(`messages out of log-time order at ${m.logTime}`);
  last = m.logTime;
  const entry = out.channels[ch.topic];
  entry.read += 1;
  total += 1;
  const decoder = decoders.get(m.channelId);
  if (!decoder) continue;
  let msg;
  try {
    msg = decoder.readMessage(m.data);
  } catch (e) {
    fail(`${ch.topic}: a message does not decode with its schema: ${e.message}`);
  }
  entry.decoded += 1;
  if (!(ch.topic in out.first)) {
    const fields = {};
    for (const [k, v] of Object.entries(msg)) {
      if (typeof v === "number" || typeof v === "string" || typeof v === "boolean") fields[k] = v;
      else if (typeof v === "bigint") fields[k] = Number(v);
      else if (Array.isArray(v) || ArrayBuffer.isView(v)) fields[`${k}.length`] = v.length;
    }
    out.first[ch.topic] = fields;
  }
}
if (total !== out.messageCount) fail(`read ${total} messages, the statistics say ${out.messageCount}`);
for (const [topic, c] of Object.entries(out.channels)) {
  if (c.read !== c.count) fail(`${topic}: read ${c.read} messages, the statistics say ${c.count}`);
}
await handle.close();
console.log(`messages ${out.messageCount}`);
console.log(`chunks ${out.chunks} ${out.compressions.join(" ")}`);
for (const [topic, c] of Object.entries(out.channels)) {
  console.log(`topic ${topic} ${c.type || "?"} ${c.count} ${c.decoded}`);
}
for (const [topic, fields] of Object.entries(out.first)) {
  for (const [k, v] of Object.entries(fields)) console.log(`first ${topic} ${k} ${v}`);
}
