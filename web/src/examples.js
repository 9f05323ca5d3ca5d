// The six tick tasks and the appendix scenes, bundled as text (esbuild's .ron loader), so the
// page needs no request for them and a static host serves it as files.
import task1 from "../../scenes/task1.ron";
import task2 from "../../scenes/task2.ron";
import task3 from "../../scenes/task3.ron";
import task4 from "../../scenes/task4.ron";
import task5 from "../../scenes/task5.ron";
import task6 from "../../scenes/task6.ron";
import exactVsCheapBox from "../../scenes/appendix/exact_vs_cheap_box.ron";
import roundedBox from "../../scenes/appendix/rounded_box.ron";
import twistedTorus from "../../scenes/appendix/twisted_torus.ron";
import unicornHorn from "../../scenes/appendix/unicorn_horn.ron";

/** Each example: the `?example=` key, the button's label and the file name in diagnostics. */
export const EXAMPLES = [
  { key: "task1", label: "Task 1", file: "task1.ron", text: task1 },
  { key: "task2", label: "Task 2", file: "task2.ron", text: task2 },
  { key: "task3", label: "Task 3", file: "task3.ron", text: task3 },
  { key: "task4", label: "Task 4", file: "task4.ron", text: task4 },
  { key: "task5", label: "Task 5", file: "task5.ron", text: task5 },
  { key: "task6", label: "Task 6", file: "task6.ron", text: task6 },
  { key: "exact_vs_cheap_box", label: "Exact vs cheap box", file: "exact_vs_cheap_box.ron", text: exactVsCheapBox },
  { key: "rounded_box", label: "Rounded box", file: "rounded_box.ron", text: roundedBox },
  { key: "twisted_torus", label: "Twisted torus", file: "twisted_torus.ron", text: twistedTorus },
  { key: "unicorn_horn", label: "Unicorn horn", file: "unicorn_horn.ron", text: unicornHorn },
];
