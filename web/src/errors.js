// A failed compile shown twice: underlined in the editor (CodeMirror lint) and listed in
// #errors, each entry starting `file:LINE:COLUMN:` as the command line prints it.
import { setDiagnostics } from "@codemirror/lint";

const list = () => document.getElementById("errors");

/** Shows `report` ({problems, text} from sdfc-web) in the list and, when given, the editor. */
export function showReport(report, editor) {
  const ul = list();
  ul.replaceChildren();
  const problems = report.problems ?? [];
  for (const p of problems) {
    const li = document.createElement("li");
    li.className = `problem ${p.kind}`;
    const head = document.createElement("a");
    head.href = "#";
    head.textContent = p.headline;
    head.addEventListener("click", (event) => {
      event.preventDefault();
      if (!editor) return;
      editor.dispatch({ selection: { anchor: Math.min(p.from, editor.state.doc.length) }, scrollIntoView: true });
      editor.focus();
    });
    li.append(head);
    for (const note of [p.label, p.help && `help: ${p.help}`].filter(Boolean)) {
      const span = document.createElement("span");
      span.className = "note";
      span.textContent = note;
      li.append(span);
    }
    ul.append(li);
  }
  if (problems.length === 0) {
    const li = document.createElement("li");
    li.className = "problem";
    li.textContent = report.text.trim();
    ul.append(li);
  }
  ul.title = report.text;
  ul.hidden = false;
  if (editor) {
    const length = editor.state.doc.length;
    const diagnostics = problems.map((p) => {
      const from = Math.min(p.from, length);
      // An empty span (the end of the text, say) still gets a visible mark.
      const to = Math.min(Math.max(p.to, from + 1), length);
      const message = [p.message, p.label, p.help && `help: ${p.help}`].filter(Boolean).join("\n");
      return { from: Math.min(from, to), to, severity: "error", message };
    });
    editor.dispatch(setDiagnostics(editor.state, diagnostics));
  }
}

/** Empties the list and the editor's marks after a good compile. */
export function clearReport(editor) {
  const ul = list();
  ul.replaceChildren();
  ul.hidden = true;
  if (editor) editor.dispatch(setDiagnostics(editor.state, []));
}
