// RON syntax highlighting for CodeMirror 6: a small stream tokenizer (RON has no Lezer
// grammar). Struct names are types, `name:` keys are properties, and comments nest as in RON.
import { StreamLanguage } from "@codemirror/language";

const IDENT = /^[A-Za-z_][A-Za-z0-9_]*/;
const NUMBER = /^[-+]?(0x[0-9a-fA-F_]+|0b[01_]+|0o[0-7_]+|(\d[\d_]*(\.[\d_]*)?|\.\d[\d_]*)([eE][-+]?\d+)?|inf|NaN)/;

function blockComment(stream, state) {
  while (!stream.eol()) {
    if (stream.match("/*")) state.depth++;
    else if (stream.match("*/")) {
      state.depth--;
      if (state.depth === 0) break;
    } else stream.next();
  }
  return "comment";
}

function string(stream, state) {
  let escaped = false;
  let ch;
  while ((ch = stream.next()) != null) {
    if (ch === '"' && !escaped) {
      state.inString = false;
      return "string";
    }
    escaped = !escaped && ch === "\\";
  }
  return "string";
}

/** The RON language for the editor. */
export const ron = StreamLanguage.define({
  name: "ron",
  startState: () => ({ depth: 0, inString: false }),
  token(stream, state) {
    if (state.depth > 0) return blockComment(stream, state);
    if (state.inString) return string(stream, state);
    if (stream.eatSpace()) return null;
    if (stream.match("//")) {
      stream.skipToEnd();
      return "comment";
    }
    if (stream.match("/*")) {
      state.depth = 1;
      return blockComment(stream, state);
    }
    if (stream.eat('"')) {
      state.inString = true;
      return string(stream, state);
    }
    if (stream.match(NUMBER)) return "number";
    const word = stream.match(IDENT);
    if (word) {
      const name = word[0];
      if (name === "true" || name === "false" || name === "None" || name === "Some") return "atom";
      if (stream.match(/^\s*:(?!:)/, false)) return "propertyName";
      return /^[A-Z]/.test(name) ? "typeName" : "variableName";
    }
    const ch = stream.next();
    if ("()[]{}".includes(ch)) return "bracket";
    if (ch === "," || ch === ":") return "punctuation";
    return "invalid";
  },
  languageData: { commentTokens: { line: "//", block: { open: "/*", close: "*/" } } },
});
