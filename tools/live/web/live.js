// The live page: the command box posts to /command, the status line polls /state, the view is the
// /stream of JPEG frames (docs/live.md).
"use strict";
const form = document.getElementById("command-form");
const box = document.getElementById("command");
const error = document.getElementById("error");
const history = document.getElementById("history");
const status = document.getElementById("status");
const pause = document.getElementById("pause");
const factor = document.getElementById("factor");

// The last commands of the session (every client's), newest last.
let shownHistory = "";
function showHistory(entries) {
  const key = JSON.stringify(entries);
  if (key === shownHistory) return;
  shownHistory = key;
  history.replaceChildren(...entries.map((e) => {
    const item = document.createElement("li");
    const at = document.createElement("span");
    at.className = "time";
    at.textContent = e.time_s.toFixed(2) + " s";
    item.append(at, e.input + (e.canonical !== e.input ? "  →  " + e.canonical : ""));
    return item;
  }));
  history.scrollTop = history.scrollHeight;
}

form.addEventListener("submit", async (event) => {
  event.preventDefault();
  const text = box.value;
  const answer = await fetch("/command", { method: "POST", headers: { "Content-Type": "text/plain; charset=utf-8" }, body: text });
  const reply = await answer.json();
  if (reply.ok) {
    // Read, and done, but not quite as asked (a jump clamped to what the model can, a turn kept
    // for the next 走れ): said where errors are, as a warning.
    error.textContent = reply.warnings.length ? "warning: " + reply.warnings.join("; ") : "";
    error.className = reply.warnings.length ? "warning" : "";
    box.value = "";
  } else {
    error.className = "";
    error.textContent = reply.error;
  }
});

async function control(body) {
  const answer = await fetch("/control", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const reply = await answer.json();
  if (!reply.ok) error.textContent = reply.error;
  return reply;
}
pause.addEventListener("click", () => control({ action: pause.textContent === "pause" ? "pause" : "resume" }));
document.getElementById("restart").addEventListener("click", () => control({ action: "restart" }));
factor.addEventListener("change", (event) => control({ action: "speed", factor: Number(event.target.value) }));

// The session's speed factor, as another client (or a script of /control) may have set it; not while
// this one is choosing.
function showFactor(value) {
  if (document.activeElement === factor) return;
  const key = String(value);
  if (![...factor.options].some((o) => o.value === key)) factor.add(new Option(key + "×", key));
  factor.value = key;
}

async function poll() {
  try {
    const s = await (await fetch("/state")).json();
    status.textContent = `${s.state} · ${s.speed_kmh.toFixed(1)} km/h · heading ${s.heading_deg.toFixed(0)}° · ` +
                         `${s.time_s.toFixed(2)} s${s.paused ? " (paused)" : ""}${s.speed_factor !== 1 ? " · " + s.speed_factor + "×" : ""}` +
                         ` · frame ${s.frame} (${s.spp} spp)` + (s.last_command ? ` · last: ${s.last_command}` : "");
    status.dataset.state = s.state;
    status.dataset.commands = s.commands;
    pause.textContent = s.paused ? "resume" : "pause";
    showFactor(s.speed_factor);
    showHistory(s.history);
  } catch (e) {
    status.textContent = "hashire live is not answering";
  }
  setTimeout(poll, 200);
}
poll();
