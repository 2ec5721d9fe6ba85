// The annotation page in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core): the panel's reference image loads, a zone drawn by dragging on it is
// saved, and after a reload the page shows it again. No console error, no failed request.
// Usage: NODE_PATH=.../node_modules node annotate_page_test.cjs URL SCREENSHOT.png
const { chromium } = require("playwright-core");

(async () => {

const [url, screenshot] = process.argv.slice(2);
const fail = (message) => { console.error("FAIL: " + message); process.exit(1); };

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-proxy-server"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push("console: " + m.text()); });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("requestfailed", (r) => problems.push("request failed: " + r.url()));

  await page.goto(url);
  await page.waitForFunction(() => document.querySelector("#panel option[value='wall']") !== null, null, { timeout: 10000 });
  // The reference image sets the canvas to its size (the demo camera's 640 x 480).
  await page.waitForFunction(() => document.getElementById("canvas").width === 640, null, { timeout: 10000 });
  const before = await page.locator("#buttons li").count();
  if (before !== 4) fail(`the panel lists ${before} buttons, expected the demo's 4`);

  await page.fill("#button-id", "door");
  await page.selectOption("#type", "push");
  await page.selectOption("#operation", "momentary");
  await page.selectOption("#role", "press");
  const box = await page.locator("#canvas").boundingBox();
  const sx = box.width / 640, sy = box.height / 480;
  await page.mouse.move(box.x + 100 * sx, box.y + 200 * sy);
  await page.mouse.down();
  await page.mouse.move(box.x + 130 * sx, box.y + 215 * sy, { steps: 5 });
  await page.mouse.move(box.x + 140 * sx, box.y + 230 * sy, { steps: 5 });
  await page.mouse.up();
  if ((await page.locator("#buttons li").count()) !== 5) fail("the drawn zone did not add button 'door'");
  await page.click("#save");
  await page.waitForFunction(() => document.getElementById("status").textContent === "saved", null, { timeout: 10000 })
      .catch(async () => fail("not saved: " + (await page.textContent("#status"))));

  await page.reload();
  await page.waitForFunction(() => document.querySelector("#buttons li[data-button='door']") !== null, null, { timeout: 10000 })
      .catch(() => fail("after a reload the page does not list button 'door'"));
  const text = await page.textContent("#buttons li[data-button='door']");
  const m = /press \[(\d+), (\d+), (\d+), (\d+)\]/.exec(text);
  const want = [100, 200, 140, 230];  // as dragged, within the page's rounding to a pixel
  if (!m || m.slice(1).some((x, i) => Math.abs(Number(x) - want[i]) > 1.5)) {
    fail(`button 'door' reads '${text}', expected its press zone [100, 200, 140, 230]`);
  }
  // The canvas shows the image: not one flat colour.
  const distinct = await page.evaluate(() => {
    const c = document.getElementById("canvas");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  });
  if (distinct < 50) fail(`the canvas looks blank (${distinct} colours)`);
  // A bad save is refused with the server's message and changes nothing (the browser logs
  // the 400 it gets: the one console error allowed from here on).
  const clean = problems.length;
  await page.fill("#button-id", "door");
  await page.selectOption("#operation", "alternating");  // a push button is momentary or latching
  await page.mouse.move(box.x + 300 * sx, box.y + 300 * sy);
  await page.mouse.down();
  await page.mouse.move(box.x + 320 * sx, box.y + 320 * sy, { steps: 3 });
  await page.mouse.up();
  await page.click("#save");
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("not saved"), null, { timeout: 10000 })
      .catch(async () => fail("a push button 'alternating' was not refused: " + (await page.textContent("#status"))));
  await page.screenshot({ path: screenshot });
  const unexpected = problems.filter((p, i) => i < clean || !p.includes("status of 400"));
  if (unexpected.length) fail(unexpected.join("; "));
  console.log("PASS");
} finally {
  await browser.close();
}
})().catch((e) => { console.error("FAIL: " + (e && e.stack || e)); process.exit(1); });
