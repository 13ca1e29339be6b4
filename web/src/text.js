// Text from outside (a link's parameter, a stored name, an error's message) as the page shows
// it: no character that is not seen, so nothing can break a line, drive a terminal or reverse
// the page's own words around it. No imports: the pure modules and the workers share it.

// biome-ignore lint/suspicious/noControlCharactersInRegex: escaping them is the point.
const INVISIBLE = /[\u0000-\u001f\u007f-\u009f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069]/g;

/** The bidirectional-formatting characters (marks, embeddings, overrides, isolates). */
export const BIDI_FORMATTING = /[\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]/g;

/**
 * `text` with control and bidirectional-formatting characters written out: a newline as
 * `\n`, the others as `\u{…}` (a U+202E shows as `\u{202e}` instead of reversing the line).
 * @param {string} text
 */
export const visible = (text) =>
  text.replace(INVISIBLE, (c) => (c === "\n" ? "\\n" : `\\u{${c.charCodeAt(0).toString(16)}}`));
