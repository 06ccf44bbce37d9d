// Opens a glissade report in headless Chromium (playwright-core, the browser of the machine) and
// measures what the page shows; test_report_browser.cpp judges the measurements.
//
//   node check_page.mjs NODE_MODULES CHROMIUM REPORT.html OUT_DIR
//
// Writes OUT_DIR/report.png (the whole page) and prints one JSON object:
//   errors            console errors and uncaught exceptions of the page
//   requests          requests other than the report file itself (a self-contained page makes none)
//   canvas            {width, height, mean, deviation} of the 3D view's pixels (luminance, 0..255)
//   plots             hook plots() with, per plot, `coloured`: saturated pixels on its canvas (axes,
//                     grid and limit lines are grey: coloured pixels are drawn data)
//   slider            after Home and End on the time slider: the state shown, its time, drawnPose(), and the
//                     fraction of the 3D view's pixels that changed between the two
//   steps             for every state, reached with ArrowRight from Home: state, and per contact point drawnContact()
//   contactModes      hook contactModes(contact) per contact point name
//   slipSpeeds        hook plotData('slip-speed')
//   modeColors        hook modeColors()
//   ground            hook drawnGround(): the boxes, heightfields and friction patches drawn, the legend
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [nodeModules, chromiumPath, reportFile, outDir] = process.argv.slice(2);
if (!outDir) {
  console.error('usage: node check_page.mjs NODE_MODULES CHROMIUM REPORT.html OUT_DIR');
  process.exit(2);
}
const { chromium } = createRequire(resolve(nodeModules, 'package.json'))('playwright-core');
mkdirSync(outDir, { recursive: true });
const reportUrl = pathToFileURL(resolve(reportFile)).href;

// Image statistics computed in the page from a PNG screenshot (the browser decodes it).
async function imageStats(page, pngs) {
  return page.evaluate(async (images) => {
    const decode = async (base64) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height);
    };
    const decoded = await Promise.all(images.map(decode));
    const first = decoded[0];
    const d = first.data;
    let sum = 0;
    let squares = 0;
    let coloured = 0;
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      sum += y;
      squares += y * y;
      if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) coloured += 1;
    }
    const n = d.length / 4;
    const mean = sum / n;
    const stats = { width: first.width, height: first.height, mean, deviation: Math.sqrt(Math.max(squares / n - mean * mean, 0)), coloured };
    if (decoded.length === 2) {
      const e = decoded[1].data;
      let changed = 0;
      for (let i = 0; i < Math.min(d.length, e.length); i += 4)
        if (Math.abs(d[i] - e[i]) + Math.abs(d[i + 1] - e[i + 1]) + Math.abs(d[i + 2] - e[i + 2]) > 30) changed += 1;
      stats.changed = changed / n;
    }
    return stats;
  }, pngs.map((png) => png.toString('base64')));
}

const profile = mkdtempSync(join(tmpdir(), 'glissade-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: chromiumPath,
  headless: true,
  viewport: { width: 1280, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--no-first-run'],
});
const result = { errors: [], requests: [] };
try {
  const page = context.pages()[0] ?? (await context.newPage());
  page.on('console', (m) => { if (m.type() === 'error') result.errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => result.errors.push(`exception: ${e.message}`));
  page.on('request', (r) => { if (r.url() !== reportUrl) result.requests.push(r.url()); });
  await page.goto(reportUrl);
  await page.waitForFunction(() => window.glissadeReport?.frames() > 0, null, { timeout: 30000 });

  const hook = (name, ...args) => page.evaluate(([n, a]) => window.glissadeReport[n](...a), [name, args]);
  // An input, then the state it asks for on screen (the page shows and draws a state in one frame).
  const settle = async (action, state) => {
    await action();
    await page.waitForFunction((k) => window.glissadeReport.state() === k, state, { timeout: 10000 });
  };
  if (await hook('playing')) await page.click('#play');
  await page.uncheck('#follow');  // a fixed camera: pixels change only where the robot moves
  const canvas = page.locator('#scene canvas');

  const states = await hook('stateCount');
  await page.locator('#time').focus();
  await settle(() => page.keyboard.press('Home'), 0);
  const startImage = await canvas.screenshot();
  const start = { state: await hook('state'), time: await hook('time'), pose: await hook('drawnPose') };
  await settle(() => page.keyboard.press('End'), states - 1);
  const endImage = await canvas.screenshot();
  const end = { state: await hook('state'), time: await hook('time'), pose: await hook('drawnPose') };
  result.canvas = await imageStats(page, [startImage]);
  result.slider = { start, end, changed: (await imageStats(page, [startImage, endImage])).changed };

  const contacts = await hook('contacts');
  result.steps = [];
  await settle(() => page.keyboard.press('Home'), 0);
  for (let k = 0; k < states; ++k) {
    if (k > 0) await settle(() => page.keyboard.press('ArrowRight'), k);
    result.steps.push(await page.evaluate((names) => {
      const r = window.glissadeReport;
      return { state: r.state(), contacts: Object.fromEntries(names.map((f) => [f, r.drawnContact(f)])) };
    }, contacts));
  }
  result.contactModes = Object.fromEntries(await Promise.all(contacts.map(async (f) => [f, await hook('contactModes', f)])));
  result.slipSpeeds = await hook('plotData', 'slip-speed');
  result.modeColors = await hook('modeColors');
  result.ground = await hook('drawnGround');

  result.plots = await hook('plots');
  for (const plot of result.plots)
    plot.coloured = (await imageStats(page, [await page.locator(`[data-plot="${plot.id}"] canvas`).screenshot()])).coloured;

  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: join(outDir, 'report.png'), fullPage: true });
} catch (error) {
  result.errors.push(`check_page.mjs: ${error.message}`);
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
process.stdout.write(`${JSON.stringify(result)}\n`);
