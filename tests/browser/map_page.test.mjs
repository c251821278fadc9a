// The map explorer page in a real browser: Debian's chromium, headless, driven by puppeteer-core.
//   node map_page.test.mjs DRFT_BINARY SOURCE_DIR OUT_DIR
// Makes a small DRFT map (3 gravities, a medium whose name is markup), a tiny DEM map and a DRFT map
// on the same grid, then checks: the tooltip of a known cell, one trajectory per gravity with the
// stored number of points, keyboard focus, the DEM/DRFT report, a phone viewport, no console
// errors, no network requests, no dialogs (the medium's "script" never runs). Screenshots at
// 1280 x 800 are left in OUT_DIR.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import puppeteer from "puppeteer-core";

const [drft, source, out] = process.argv.slice(2);
if (!drft || !source || !out) {
  console.error("usage: node map_page.test.mjs DRFT_BINARY SOURCE_DIR OUT_DIR");
  process.exit(2);
}
const browserPath = process.env.DRFT_CHROMIUM || "/usr/bin/chromium";
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });

let failures = 0;
function check(ok, what) {
  console.log((ok ? "ok   " : "FAIL ") + what);
  if (!ok) failures++;
}
const run = (args) => execFileSync(drft, args, { stdio: ["ignore", "pipe", "inherit"] }).toString();

// ---- the maps --------------------------------------------------------------------------------
const HOSTILE = "</script><script>alert(1)</script>";
const medium = JSON.parse(fs.readFileSync(path.join(source, "data/media/generic_li2013.json"), "utf8"));
medium.name = HOSTILE;
fs.writeFileSync(path.join(out, "hostile_medium.json"), JSON.stringify(medium));
const drftConfig = {
  gravity: ["earth", "moon", "bennu"],
  projectile: { radius_m: 0.00808, density_kgpm3: 2500 },
  medium: path.join(out, "hostile_medium.json"),
  map: { froude: { min: 3.553, max: 24.87, count: 9 }, angle_deg: { min: 20, max: 70, count: 9 } },
};
fs.writeFileSync(path.join(out, "drft_map.json"), JSON.stringify(drftConfig));
run(["map", path.join(out, "drft_map.json"), "-o", path.join(out, "drft"), "-q", "--threads", "2"]);

// The tiny DEM map (tests/data/dem_map) and a DRFT map on its grid, then the report of both.
const tiny = JSON.parse(fs.readFileSync(path.join(source, "tests/data/dem_map/tiny_map.json"), "utf8"));
tiny.bed.config = path.join(source, "tests/data/dem_map/tiny_bed.json");
fs.writeFileSync(path.join(out, "dem_map.json"), JSON.stringify(tiny));
run(["dem", "map", path.join(out, "dem_map.json"), "-o", path.join(out, "dem"), "-q", "--threads", "2", "--no-pictures"]);
const same = { gravity: tiny.gravity, projectile: tiny.projectile, medium: "generic_li2013",
  map: { froude: tiny.map.froude, angle_deg: tiny.map.angle_deg } };
fs.writeFileSync(path.join(out, "drft_same_grid.json"), JSON.stringify(same));
run(["map", path.join(out, "drft_same_grid.json"), "-o", path.join(out, "drft_same"), "-q", "--no-pictures"]);
run(["report", path.join(out, "dem"), path.join(out, "drft_same"), "-o", path.join(out, "compare.html"), "-q"]);

// map.csv of the DRFT map: the expected values.
const csv = fs.readFileSync(path.join(out, "drft", "map.csv"), "utf8").trim().split("\n").map((l) => l.split(","));
const head = csv.shift();
const col = (name) => head.indexOf(name);

// ---- the browser -------------------------------------------------------------------------------
const browser = await puppeteer.launch({
  executablePath: browserPath,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-extensions", "--allow-file-access-from-files"],
});

async function open(file, viewport) {
  const page = await browser.newPage();
  await page.setViewport(viewport);
  const log = { errors: [], requests: [], dialogs: [] };
  page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") log.errors.push(m.text()); });
  page.on("pageerror", (e) => log.errors.push(String(e)));
  page.on("dialog", async (d) => { log.dialogs.push(d.message()); await d.dismiss(); });
  const url = pathToFileURL(file).href;
  page.on("request", (r) => { if (r.url() !== url) log.requests.push(r.url()); });
  const t0 = Date.now();
  await page.goto(url, { waitUntil: "load" });
  await page.waitForFunction(() => window.drftExplorer !== undefined, { timeout: 10000 });
  log.loadMs = Date.now() - t0;
  return { page, log };
}

try {
  // --- one DRFT map at 1280 x 800 -------------------------------------------------------------
  const { page, log } = await open(path.join(out, "drft", "map.html"), { width: 1280, height: 800 });
  console.log(`     loaded map.html (${fs.statSync(path.join(out, "drft", "map.html")).size} bytes) in ${log.loadMs} ms`);
  const ia = 4, jf = 6, g = 1;  // a known cell: angle index 4, Fr index 6, Moon
  const row = csv[(g * 9 + ia) * 9 + jf];
  const at = await page.evaluate((g, ia, jf) => window.drftExplorer.cellCentre(0, g, ia, jf), g, ia, jf);
  await page.mouse.move(at.x, at.y);
  const tip = await page.$eval("#tooltip", (e) => ({ text: e.textContent, hidden: e.hidden }));
  check(!tip.hidden, "hovering a cell shows the tooltip");
  const fr = Number(row[col("froude")]).toFixed(3), angle = Number(row[col("angle_deg")]).toFixed(2);
  check(tip.text.includes("Fr " + fr) && tip.text.includes("launch angle " + angle),
    `tooltip names the cell's Fr ${fr} and angle ${angle}: ${JSON.stringify(tip.text)}`);
  const outcome = row[col("outcome")];
  check(tip.text.includes("outcome " + outcome), `tooltip gives the outcome ${outcome}`);
  check(tip.text.includes("max depth " + Number(row[col("max_depth_over_radius")]).toFixed(3) + " R"), "tooltip gives the max depth");
  check(tip.text.includes("end time " + Number(row[col("end_time_scaled")]).toFixed(2)), "tooltip gives the end time");
  for (const [name, gi] of [["Earth", 0], ["Moon", 1], ["Bennu", 2]]) {
    const gv = Number(csv[gi * 81][col("gravity_mps2")]);
    const v = (Number(row[col("froude")]) * Math.sqrt(gv * 0.00808)).toFixed(3);
    check(tip.text.includes(name + " " + v + " m/s"), `tooltip gives the speed at ${name}: ${v} m/s`);
  }

  await page.mouse.click(at.x, at.y);
  await page.waitForSelector('svg[data-kind="xz"] polyline.traj');
  const lines = await page.$$eval('svg[data-kind="xz"] polyline.traj', (ps) =>
    ps.map((p) => ({ g: p.dataset.gravity, n: Number(p.dataset.points), pts: p.getAttribute("points").trim().split(/\s+/).length })));
  const stored = await page.evaluate((ia, jf) => {
    const m = JSON.parse(document.getElementById("drft-data").textContent).maps[0];
    const s = m.paths.stride, nfs = Math.ceil(m.froude.length / s);
    return m.paths.sets[0][0][(ia / s) * nfs + jf / s].t.length;
  }, ia, jf);
  check(lines.length === 3, `one trajectory per gravity (${lines.length} of 3)`);
  check(new Set(lines.map((l) => l.g)).size === 3, "the three trajectories belong to the three gravities");
  check(lines.every((l) => l.n === stored && l.pts === stored), `every trajectory has the stored ${stored} points`);
  const depthLines = await page.$$eval('svg[data-kind="dt"] polyline.traj', (ps) => ps.length);
  check(depthLines === 3, "depth against scaled time: one curve per gravity");
  check((await page.$$('svg[data-kind="xz"] circle.disc')).length === 3, "the disc at max depth is drawn");
  check((await page.$$('svg[data-kind="xz"] line.surface')).length === 1, "the surface line is drawn");
  await page.screenshot({ path: path.join(out, "map_1280x800.png") });

  // Keyboard: Tab to the first panel, move right, Enter.
  await page.mouse.move(1, 1);
  await page.focus('canvas[data-map="0"][data-gravity="0"]');
  await page.keyboard.press("ArrowRight");
  const kTip = await page.$eval("#tooltip", (e) => e.textContent);
  const m0 = csv[(0 * 9 + 8) * 9 + 1];  // focus starts at the top-left cell (highest angle, lowest Fr)
  check(kTip.includes("Fr " + Number(m0[col("froude")]).toFixed(3)) && kTip.includes("launch angle " + Number(m0[col("angle_deg")]).toFixed(2)),
    "arrow keys move the focused cell (tooltip follows)");
  await page.keyboard.press("Enter");
  const title = await page.$eval("#detail-title", (e) => e.textContent);
  check(title.includes(Number(m0[col("froude")]).toFixed(3)), "Enter draws the focused cell's trajectories");

  // The hostile medium name is text.
  const sub = await page.$eval("#subtitle", (e) => e.textContent);
  check(sub.includes(HOSTILE), "a medium named </script><script>alert(1)</script> shows as that text");
  check((await page.$$("script")).length === 2, "the page has exactly its two script elements");
  check(log.dialogs.length === 0, "no dialog opened (nothing from the config ran)");
  check(log.errors.length === 0, "no console errors: " + JSON.stringify(log.errors));
  check(log.requests.length === 0, "no network requests: " + JSON.stringify(log.requests));
  await page.close();

  // --- phone viewport ---------------------------------------------------------------------------
  const phone = await open(path.join(out, "drft", "map.html"), { width: 390, height: 844, isMobile: true, hasTouch: true, deviceScaleFactor: 2 });
  const widths = await phone.page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    canvas: Math.max(...[...document.querySelectorAll("canvas[data-map]")].map((c) => c.getBoundingClientRect().right)),
  }));
  check(widths.scroll <= 391 && widths.canvas <= 391, `phone viewport: nothing wider than the screen (${JSON.stringify(widths)})`);
  await phone.page.screenshot({ path: path.join(out, "map_phone.png") });
  check(phone.log.errors.length === 0 && phone.log.requests.length === 0, "phone: no console errors, no requests");
  await phone.page.close();

  // --- DEM beside DRFT ----------------------------------------------------------------------------
  const cmp = await open(path.join(out, "compare.html"), { width: 1280, height: 800 });
  check((await cmp.page.$$("canvas[data-map]")).length === 4, "report of two maps: 2 gravities x 2 maps of panels");
  check(await cmp.page.$eval("#disagree-label", (e) => !e.hidden), "the disagreement view is offered");
  const c = await cmp.page.evaluate(() => window.drftExplorer.cellCentre(0, 0, 1, 1));
  await cmp.page.mouse.click(c.x, c.y);
  await cmp.page.waitForSelector('svg[data-kind="xz"] polyline.traj');
  const series = await cmp.page.$$eval('svg[data-kind="xz"] polyline.traj', (ps) => ps.map((p) => p.dataset.map + ":" + p.dataset.gravity + ":" + p.dataset.position));
  const dem = series.filter((s) => s.startsWith("0:")), dr = series.filter((s) => s.startsWith("1:"));
  check(dem.length === 4, `a DEM cell: both positions at both gravities (${dem.length} of 4)`);
  check(dr.length === 2, `and the DRFT trajectory beside it at both gravities (${dr.length} of 2)`);
  await cmp.page.screenshot({ path: path.join(out, "compare_1280x800.png") });
  check(cmp.log.errors.length === 0 && cmp.log.requests.length === 0, "compare page: no console errors, no requests: " + JSON.stringify(cmp.log));
  await cmp.page.close();
} catch (e) {
  console.log("FAIL " + (e && e.stack ? e.stack : e));
  failures++;
} finally {
  await browser.close();
}
console.log(failures ? `${failures} check(s) failed` : "all browser checks passed");
process.exit(failures ? 1 : 0);
