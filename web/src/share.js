// The scene text in the URL fragment. `#ron=<base64url>` is the plain form of the URL
// contract (what tests and embedders write by hand); the page's own share links use
// `#z=<base64url of deflate-raw>`, which is several times shorter for real scenes.

function toBase64url(bytes) {
  let binary = "";
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64url(text) {
  const b64 = text.replace(/-/g, "+").replace(/_/g, "/");
  const binary = atob(b64 + "=".repeat((4 - (b64.length % 4)) % 4));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

async function pipe(bytes, stream) {
  const out = new Response(new Blob([bytes]).stream().pipeThrough(stream));
  return new Uint8Array(await out.arrayBuffer());
}

/** `#ron=` of `text`, uncompressed. */
export function plainFragment(text) {
  return "ron=" + toBase64url(new TextEncoder().encode(text));
}

/** `#z=` of `text`, deflate-compressed. */
export async function compressedFragment(text) {
  const packed = await pipe(new TextEncoder().encode(text), new CompressionStream("deflate-raw"));
  return "z=" + toBase64url(packed);
}

/** The scene text a fragment (without `#`) carries, or null; throws on a damaged one. */
export async function textFromFragment(fragment) {
  const params = new URLSearchParams(fragment);
  if (params.has("z")) {
    const bytes = await pipe(fromBase64url(params.get("z")), new DecompressionStream("deflate-raw"));
    return new TextDecoder("utf-8", { fatal: true }).decode(bytes);
  }
  if (params.has("ron")) {
    return new TextDecoder("utf-8", { fatal: true }).decode(fromBase64url(params.get("ron")));
  }
  return null;
}
