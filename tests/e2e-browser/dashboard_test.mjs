// Opens the dashboard in Debian's chromium (driven by playwright-core), waits for robots and
// doors to be drawn from the live stream, submits a chain by clicking two points on the map,
// waits for the new tasks in the table and saves a screenshot.
//   node dashboard_test.mjs BASE_URL SCREENSHOT.png USER_DATA_DIR
import { chromium } from 'playwright-core';

const [base, screenshot, userDataDir] = process.argv.slice(2);
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const fail = (msg) => { console.error(`FAIL: ${msg}`); process.exitCode = 1; };

const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath,
  headless: true,
  viewport: { width: 1600, height: 1100 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = context.pages()[0] ?? await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // HTTP errors the test provokes on purpose show up as "Failed to load resource".
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) errors.push(m.text());
  });
  // Count what went to the network: everything must come from the server under test.
  const foreign = [];
  page.on('request', (r) => { if (!r.url().startsWith(base)) foreign.push(r.url()); });

  await page.goto(base + '/', { waitUntil: 'load' });
  await page.waitForFunction(() => {
    const c = document.getElementById('map');
    return c && Number(c.dataset.robots) >= 2 && Number(c.dataset.doors) > 0 &&
           Number(c.dataset.stations) > 0;
  }, null, { timeout: 60000 });
  const drawn = await page.$eval('#map', (c) => ({ ...c.dataset }));
  console.log(`drawn: ${drawn.robots} robots, ${drawn.doors} doors, ${drawn.stations} stations`);
  await page.waitForFunction(() => document.body.dataset.live === 'on', null, { timeout: 10000 });

  // An API error is shown from its AIP-193 body: a point in the map's margin, off the building.
  const box = await page.$eval('#map', (c) => { const r = c.getBoundingClientRect(); return [r.left, r.top]; });
  await page.mouse.click(box[0] + 3, box[1] + 3);
  await page.click('#submit-task');
  await page.waitForSelector('#form-message.error', { timeout: 15000 });
  const error = await page.textContent('#form-message');
  console.log(`form error shown: ${error}`);
  if (!/INVALID_ARGUMENT/.test(error)) fail(`expected an INVALID_ARGUMENT message, got '${error}'`);
  await page.click('#clear-points');

  // Two points in rooms of the shipped office (README examples): a chain of two tasks.
  for (const p of [{ x: 9.4, y: 12 }, { x: 15.6, y: 12 }]) {
    const xy = await page.evaluate((q) => window.roomwise.worldToClient(q), p);
    if (!xy) throw new Error('the map is not ready');
    await page.mouse.click(xy[0], xy[1]);
  }
  const points = await page.$eval('#map', (c) => c.dataset.points);
  if (points !== '2') fail(`expected 2 clicked points, the map has ${points}`);
  await page.click('#submit-task');
  await page.waitForSelector('#form-message.ok, #form-message.error', { timeout: 15000 });
  const message = await page.textContent('#form-message');
  console.log(`form: ${message}`);
  const ids = (await page.getAttribute('#form-message', 'data-task-ids') || '').split(',').filter(Boolean);
  if (ids.length !== 2) throw new Error(`submission failed: ${message}`);
  console.log(`submitted task ids: ${ids.join(' ')}`);  // read by dashboard_e2e.sh's audit
  await page.waitForSelector(`#tasks tr[data-task-id="${ids[1]}"]`, { timeout: 15000 });
  const row = await page.textContent(`#tasks tr[data-task-id="${ids[1]}"]`);
  console.log(`task table row: ${row}`);

  // The prediction and its uncertainty are drawn; the ground truth appears because the server
  // has the file.
  await page.waitForFunction(() => Number(document.getElementById('heat-predicted').dataset.doors) > 0 &&
                                   Number(document.getElementById('heat-uncertainty').dataset.doors) > 0,
                             null, { timeout: 20000 });
  const model = await page.textContent('#model-name');
  console.log(`prediction heatmap: model ${model}`);
  // The server runs its default predictor (auto).
  if (model !== 'auto') fail(`the heatmap names the model '${model}', the server runs auto`);
  // Every door has its prediction now and a next-likely-open cell in the doors table.
  await page.waitForFunction(() => {
    const t = document.getElementById('doors');
    return Number(t.dataset.rows) > 0 && t.dataset.predicted === t.dataset.rows;
  }, null, { timeout: 20000 });
  const doorRow = await page.textContent('#doors tbody tr');
  console.log(`doors table row: ${doorRow}`);
  if (!/±/.test(doorRow) || !/(now|[0-9]{2}:[0-9]{2}$|not within)/.test(doorRow)) {
    fail(`the doors table row shows no prediction or next likely open time: '${doorRow}'`);
  }
  // A cell's numbers under the pointer.
  const heat = await page.$eval('#heat-predicted', (c) => { const r = c.getBoundingClientRect(); return [r.left, r.top]; });
  await page.mouse.move(heat[0] + 70 + 10 * 20 + 5, heat[1] + 16 + 5);
  const readout = await page.textContent('#heat-cell');
  console.log(`heatmap cell: ${readout}`);
  if (!/prediction \(auto\) [0-9.]+ ± [0-9.]+/.test(readout)) fail(`no cell readout: '${readout}'`);
  const truthShown = await page.isVisible('#truth-figure');
  if (!truthShown) fail('the ground-truth heatmap is hidden although the server has a truth file');
  await page.waitForFunction(() => Number(document.getElementById('heat-truth').dataset.doors) > 0,
                             null, { timeout: 20000 });

  await page.waitForTimeout(1500);  // one more live update, so the screenshot shows it moving
  await page.screenshot({ path: screenshot, fullPage: true });
  console.log(`screenshot: ${screenshot}`);
  if (errors.length) fail(`errors in the page: ${errors.join(' | ')}`);
  if (foreign.length) fail(`requests to other hosts: ${foreign.join(' ')}`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  await context.close();
}
