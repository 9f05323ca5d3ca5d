// The scene editor: CodeMirror 6 with RON highlighting and the lint gutter that shows the
// compiler's diagnostics inline.
import { basicSetup, EditorView } from "codemirror";
import { keymap } from "@codemirror/view";
import { indentWithTab } from "@codemirror/commands";
import { lintGutter } from "@codemirror/lint";
import { ron } from "./ron.js";

/** An editor in `parent` holding `text`; `changed()` runs after every edit of the text. */
export function createEditor(parent, text, changed) {
  return new EditorView({
    doc: text,
    parent,
    extensions: [
      basicSetup,
      keymap.of([indentWithTab]),
      ron,
      lintGutter(),
      EditorView.updateListener.of((update) => {
        if (update.docChanged) changed();
      }),
    ],
  });
}
