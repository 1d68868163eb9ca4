// Reads an MCAP file with the MCAP reference reader (@mcap/core) and checks it; prints one
// JSON object on stdout, or a message on stderr and exit status 1.
//
//   node read_mcap.mjs FILE [--dump OUT.jsonl] [--topics /a,/b]
//
// Checks: McapIndexedReader opens it from the footer and summary (it verifies the summary
// CRC32) and reads every message through the chunk and message indexes, verifying every
// chunk's CRC32; McapStreamReader reads it again from the first byte to the last (record
// structure, chunk CRCs, Data End, footer); the Data End's data-section CRC32 is recomputed
// here over the bytes before it (no @mcap/core reader checks that one); the CRC fields
// must be filled (non-zero); both readers must see the same messages per channel, equal to
// the Statistics record; every schema and message must parse as JSON; log times must not
// decrease within a channel. zstd chunks are decompressed by fzstd (pure JavaScript).
// --dump writes each message of the --topics (default: all) as one JSON line
// {"topic", "log_time_ns" (string), "sequence", "message"} in the indexed reader's order.
import { readFileSync, writeFileSync } from "node:fs";
import { open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import { decompress } from "fzstd";

function fail(message) {
  process.stderr.write(`read_mcap: ${message}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
let file, dumpPath, topicFilter;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--dump") dumpPath = args[++i];
  else if (args[i] === "--topics") topicFilter = new Set(args[++i].split(","));
  else if (file === undefined) file = args[i];
  else fail(`unexpected argument '${args[i]}'`);
}
if (!file) fail("usage: node read_mcap.mjs FILE [--dump OUT.jsonl] [--topics /a,/b]");

const decompressHandlers = {
  zstd: (buffer, decompressedSize) => {
    const out = decompress(buffer, new Uint8Array(Number(decompressedSize)));
    if (BigInt(out.byteLength) !== decompressedSize) fail(`zstd chunk gave ${out.byteLength} bytes, expected ${decompressedSize}`);
    return out;
  },
};

try {
  // ---- indexed read ----------------------------------------------------------------------
  const handle = await open(file, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, size) => {
      const buf = new Uint8Array(Number(size));
      const { bytesRead } = await handle.read(buf, 0, Number(size), Number(offset));
      if (bytesRead !== Number(size)) throw new Error(`short read at ${offset}`);
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  if (!reader.footer || reader.footer.summaryCrc === 0) fail("the footer has no summary CRC");
  if (reader.dataSectionCrc === undefined) fail("the Data End has no data-section CRC");
  if (!reader.statistics) fail("no Statistics record");

  const schemas = {};
  for (const [id, s] of reader.schemasById) {
    const text = new TextDecoder().decode(s.data);
    try {
      JSON.parse(text);
    } catch (e) {
      fail(`schema ${id} (${s.name}) is not JSON: ${e.message}`);
    }
    schemas[id] = { name: s.name, encoding: s.encoding };
  }
  const indexedCounts = new Map();
  const lastTime = new Map();
  const dumpLines = [];
  const textDecoder = new TextDecoder();
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const ch = reader.channelsById.get(m.channelId);
    if (!ch) fail(`message on unknown channel ${m.channelId}`);
    let message;
    try {
      message = JSON.parse(textDecoder.decode(m.data));
    } catch (e) {
      fail(`a message on ${ch.topic} at ${m.logTime} ns is not JSON: ${e.message}`);
    }
    if (lastTime.has(m.channelId) && m.logTime < lastTime.get(m.channelId)) fail(`log time decreases on ${ch.topic}`);
    lastTime.set(m.channelId, m.logTime);
    indexedCounts.set(m.channelId, (indexedCounts.get(m.channelId) ?? 0) + 1);
    if (dumpPath && (!topicFilter || topicFilter.has(ch.topic))) {
      dumpLines.push(JSON.stringify({ topic: ch.topic, log_time_ns: m.logTime.toString(), sequence: m.sequence, message }));
    }
  }
  await handle.close();

  // ---- linear read, first byte to last -----------------------------------------------------
  const bytes = new Uint8Array(readFileSync(file));
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const streamCounts = new Map();
  let dataEndOffset, dataEndCrc, footerSeen = false;
  let chunksSeen = 0;
  const compressions = new Set();
  for (let record; (record = stream.nextRecord());) {
    if (record.type === "Message") streamCounts.set(record.channelId, (streamCounts.get(record.channelId) ?? 0) + 1);
    else if (record.type === "DataEnd") dataEndCrc = record.dataSectionCrc;
    else if (record.type === "Footer") footerSeen = true;
  }
  if (!stream.done()) fail("the stream reader did not reach the end of the file");
  if (!footerSeen) fail("the stream reader saw no footer");
  for (const ci of reader.chunkIndexes) {
    ++chunksSeen;
    compressions.add(ci.compression);
  }
  // The Data End record (13 bytes) ends where the summary starts.
  dataEndOffset = Number(reader.footer.summaryStart) - 13;
  if (bytes[dataEndOffset] !== 0x0f) fail("no Data End record right before the summary");
  const dataCrc = crc32(bytes.subarray(0, dataEndOffset));
  if (dataEndCrc !== dataCrc) fail(`data-section CRC ${dataCrc} != the Data End's ${dataEndCrc}`);

  // ---- counts agree --------------------------------------------------------------------------
  const channels = [];
  let total = 0;
  for (const [id, ch] of reader.channelsById) {
    const indexed = indexedCounts.get(id) ?? 0;
    const streamed = streamCounts.get(id) ?? 0;
    const stat = reader.statistics.channelMessageCounts.get(id) ?? 0n;
    if (indexed !== streamed || BigInt(indexed) !== stat) {
      fail(`${ch.topic}: ${indexed} messages indexed, ${streamed} streamed, ${stat} in the Statistics record`);
    }
    total += indexed;
    channels.push({
      id,
      topic: ch.topic,
      message_encoding: ch.messageEncoding,
      schema_name: schemas[ch.schemaId]?.name ?? "",
      schema_encoding: schemas[ch.schemaId]?.encoding ?? "",
      count: indexed,
    });
  }
  if (BigInt(total) !== reader.statistics.messageCount) fail(`${total} messages, Statistics says ${reader.statistics.messageCount}`);
  if (reader.statistics.chunkCount !== chunksSeen) fail(`${chunksSeen} chunk indexes, Statistics says ${reader.statistics.chunkCount}`);
  if (dumpPath) writeFileSync(dumpPath, dumpLines.join("\n") + (dumpLines.length ? "\n" : ""));

  process.stdout.write(
    JSON.stringify({
      library: reader.header.library,
      profile: reader.header.profile,
      chunks: chunksSeen,
      compressions: [...compressions].sort(),
      message_count: total,
      crc_checked: { summary: reader.footer.summaryCrc, data_section: dataCrc, chunks: chunksSeen },
      channels,
    }) + "\n",
  );
} catch (e) {
  fail(e.message);
}
