// @ts-check
// Parameters inside exported files, so a figure in a course note can be regenerated: a PNG gets
// an iTXt chunk (keyword "vertebra", UTF-8 JSON), an ASCII STL gets them on its `solid` line.
// (SVG, CSV, JSON and OBJ carry them in a <desc>, a comment or a field; see plots.js, workspace.js.)

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

/** The CRC-32 of PNG chunks (ISO 3309, as in the PNG specification, section 5.5). */
export function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** PNG bytes with an iTXt chunk {keyword, text} inserted right after IHDR. */
export function pngWithText(png, keyword, text) {
  const enc = new TextEncoder();
  const data = [...enc.encode(keyword), 0, 0, 0, 0, 0, ...enc.encode(text)];
  const body = new Uint8Array(4 + data.length);
  body.set(enc.encode("iTXt"), 0);
  body.set(data, 4);
  const chunk = new Uint8Array(12 + data.length);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, data.length);
  chunk.set(body, 4);
  view.setUint32(8 + data.length, crc32(body));
  const ihdrEnd = 8 + 8 + new DataView(png.buffer, png.byteOffset).getUint32(8) + 4;
  const out = new Uint8Array(png.length + chunk.length);
  out.set(png.subarray(0, ihdrEnd), 0);
  out.set(chunk, ihdrEnd);
  out.set(png.subarray(ihdrEnd), ihdrEnd + chunk.length);
  return out;
}

/** The text chunks (tEXt, iTXt uncompressed) of a PNG as {keyword: text}. */
export function pngTexts(png) {
  const dec = new TextDecoder();
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  const out = {};
  for (let at = 8; at + 12 <= png.length; ) {
    const length = view.getUint32(at);
    const type = dec.decode(png.subarray(at + 4, at + 8));
    const data = png.subarray(at + 8, at + 8 + length);
    const zero = data.indexOf(0);
    if (type === "tEXt")
      out[dec.decode(data.subarray(0, zero))] = dec.decode(data.subarray(zero + 1));
    if (type === "iTXt" && data[zero + 1] === 0) {
      let k = zero + 3;
      k = data.indexOf(0, k) + 1; // language tag
      k = data.indexOf(0, k) + 1; // translated keyword
      out[dec.decode(data.subarray(0, zero))] = dec.decode(data.subarray(k));
    }
    at += 12 + length;
  }
  return out;
}

/** A PNG blob with the parameters recorded (keyword "vertebra"). */
export async function pngBlobWithParams(blob, params) {
  const png = new Uint8Array(await blob.arrayBuffer());
  return new Blob([pngWithText(png, "vertebra", JSON.stringify(params))], { type: "image/png" });
}

/** An ASCII STL whose `solid` line carries the parameters as JSON (readers ignore the name). */
export function stlWithParams(text, params) {
  const json = JSON.stringify(params).replace(/[\r\n]/g, " ");
  return text.replace(/^solid ?([^\r\n]*)/, (_, name) => `solid ${name || "vertebra"} ${json}`);
}
