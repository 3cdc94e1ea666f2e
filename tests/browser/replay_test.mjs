// Browser test of the replay viewer (issue 4): Debian's chromium, headless, driven by
// playwright-core.
//
//   node tests/browser/replay_test.mjs NONE.html ASTAR.html ARTIFACT_DIR
//
// NONE.html is a replay of the head-on encounter flown with `none` (it crashes), ASTAR.html
// the same encounter flown with an A* planner (it does not). Each replay is opened from
// file://, must log nothing to the console, raise no page error and load nothing from the
// network; play must advance the displayed time, the crash mark must appear for `none` and
// not for A*, and the slider must scrub back. Screenshots go to ARTIFACT_DIR (replay-none.png,
// replay-astar.png). The last line is `browser: P passed, F failed`; exit 0 when all passed.

import { mkdtempSync, mkdirSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const CHROMIUM = process.env.UAVCA_CHROMIUM || '/usr/bin/chromium';
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
              '--disable-component-update', '--no-first-run'];

function usage(message) {
  console.error(`replay_test: ${message}`);
  console.error('usage: node replay_test.mjs NONE_REPLAY.html ASTAR_REPLAY.html ARTIFACT_DIR [STUDY_INDEX.html]');
  console.log('browser: 0 passed, 2 failed');
  process.exit(1);
}

const [noneHtml, astarHtml, outDir, indexHtml] = process.argv.slice(2);
if (!noneHtml || !astarHtml || !outDir || process.argv.length > 6) usage('expected three or four arguments');
for (const f of [noneHtml, astarHtml, ...(indexHtml ? [indexHtml] : [])]) if (!existsSync(f)) usage(`no such file: ${f}`);

let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  usage(`cannot load playwright-core (run: npm ci --prefix tests/browser): ${e.message}`);
}
if (!existsSync(CHROMIUM)) usage(`no chromium at ${CHROMIUM} (apt-get install -y chromium)`);

class Failure extends Error {}
function check(cond, message) { if (!cond) throw new Failure(message); }

const displayedSeconds = async (page) => {
  const text = (await page.textContent('#time')).trim();
  const m = /^(-?\d+(?:\.\d+)?) s$/.exec(text);
  check(m, `#time shows "${text}", not "<seconds> s"`);
  return parseFloat(m[1]);
};
const shownNumber = async (page, id) => {
  const text = (await page.textContent(id)).trim();
  check(/^\d+$/.test(text), `${id} shows "${text}", not a count`);
  return parseInt(text, 10);
};

// Everything a page must not do: log to the console, throw, or reach past file: and data: URLs.
function watch(page) {
  const problems = [];
  page.on('console', (msg) => problems.push(`console ${msg.type()}: ${msg.text()}`));
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  page.on('request', (req) => {
    const url = req.url();
    if (!url.startsWith('file:') && !url.startsWith('data:')) problems.push(`network request: ${url}`);
  });
  return problems;
}

// One replay: `crashes` is the number of crash marks it must show once the crash has happened.
async function checkReplay(context, file, { name, crashes, screenshotAt }) {
  const page = await context.newPage();
  const problems = watch(page);
  const noProblems = (when) => check(problems.length === 0, `${when}: ${problems.join('; ')}`);
  try {
    await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.uavcaViewer !== undefined, null, { timeout: 5000 });
    const error = await page.evaluate(() => window.uavcaViewer.error && window.uavcaViewer.error());
    check(!error, `the viewer reports an error: ${error}`);
    noProblems('after loading');
    check(await page.evaluate(() => window.uavcaViewer.uavCount()) === 2, 'the head-on replay should have 2 UAVs');
    const duration = await page.evaluate(() => window.uavcaViewer.duration());

    // Starts at 0, with no crash.
    check(await displayedSeconds(page) === 0, 'the displayed time does not start at 0');
    check(await page.evaluate(() => window.uavcaViewer.time()) === 0, 'uavcaViewer.time() does not start at 0');
    check(await shownNumber(page, '#crashes') === 0, '#crashes is not 0 at the start');
    check(await shownNumber(page, '#survivors') === 2, '#survivors is not 2 at the start');

    // Play at 16x: the displayed time advances.
    await page.selectOption('#speed', '16');
    await page.click('#play');
    await page.waitForFunction(() => window.uavcaViewer.time() > 1, null, { timeout: 5000 })
      .catch(() => { throw new Failure('the time did not advance after pressing #play'); });
    check(await displayedSeconds(page) > 0, 'pressing #play did not advance the displayed time (#time)');

    if (crashes > 0) {
      // The crash mark appears while playing.
      await page.waitForFunction(
        () => window.uavcaViewer.crashesShown() >= 1 && document.querySelector('#crashes').textContent.trim() === '1',
        null, { timeout: 10000 })
        .catch(() => { throw new Failure('no crash mark appeared while playing the `none` replay'); });
    } else {
      // Plays to the end without a crash mark.
      await page.waitForFunction((d) => window.uavcaViewer.time() >= d - 1e-6, duration, { timeout: 15000 })
        .catch(() => { throw new Failure('playback did not reach the end of the A* replay'); });
    }
    if (await page.evaluate(() => window.uavcaViewer.playing())) await page.click('#play');

    // Scrub the slider to the end: all crashes are marked.
    await page.focus('#slider');
    await page.keyboard.press('End');
    const tEnd = await displayedSeconds(page);
    check(Math.abs(tEnd - duration) < 0.051, `scrubbing to the end shows ${tEnd} s, not ${duration.toFixed(1)} s`);
    check(await shownNumber(page, '#crashes') === crashes, `#crashes at the end is ${await shownNumber(page, '#crashes')}, expected ${crashes}`);
    check(await page.evaluate(() => window.uavcaViewer.crashesShown()) === crashes,
          `uavcaViewer.crashesShown() at the end is not ${crashes}`);
    check(await shownNumber(page, '#survivors') === (crashes ? 0 : 2), '#survivors at the end is wrong');
    const metrics = await page.evaluate(() => window.uavcaViewer.metrics());
    check(metrics.crashes === crashes, `the trace's metrics.crashes is ${metrics.crashes}, expected ${crashes}`);
    check(await shownNumber(page, '#conflicts') === metrics.conflicts,
          `#conflicts at the end is ${await shownNumber(page, '#conflicts')}, the trace's metrics say ${metrics.conflicts}`);

    // Scrub back to the start.
    await page.keyboard.press('Home');
    check(await displayedSeconds(page) === 0, 'scrubbing the slider back to the start did not bring the time back to 0');
    check(await page.evaluate(() => window.uavcaViewer.time()) === 0, 'uavcaViewer.time() is not 0 after scrubbing back');
    check(await page.evaluate(() => window.uavcaViewer.crashesShown()) === 0, 'the crash mark is still shown at time 0');
    check(await shownNumber(page, '#crashes') === 0, '#crashes is not 0 after scrubbing back');

    // Step one tick forward and back.
    await page.click('#step');
    check(Math.abs(await displayedSeconds(page) - 0.1) < 1e-9, '#step did not go one tick forward');
    await page.click('#step-back');
    check(await displayedSeconds(page) === 0, '#step-back did not go one tick back');

    // The layer toggles work without errors.
    for (const id of ['#grid-toggle', '#circles-toggle']) { await page.click(id); await page.click(id); }

    // The screenshot: the encounter at its most telling moment, zoomed in on it with the mouse
    // wheel, UAV "a" selected by clicking it.
    await page.evaluate((t) => window.uavcaViewer.setTime(t), screenshotAt);
    const box = await page.locator('#canvas').boundingBox();
    let pos = await page.evaluate(() => window.uavcaViewer.uavScreenPosition('a'));
    check(pos, `UAV a is not drawn at ${screenshotAt} s`);
    await page.mouse.move(box.x + pos.x, box.y + pos.y);
    await page.mouse.wheel(0, -600);
    await page.waitForFunction((p) => {
      const q = window.uavcaViewer.uavScreenPosition('a');
      return q && Math.abs(q.x - p.x) < 1 && Math.abs(q.y - p.y) < 1;  // zoomed about the cursor
    }, pos, { timeout: 2000 }).catch(() => {});
    pos = await page.evaluate(() => window.uavcaViewer.uavScreenPosition('a'));
    await page.mouse.click(box.x + pos.x, box.y + pos.y);
    check(await page.evaluate(() => window.uavcaViewer.selected()) === 'a', 'clicking UAV a on the canvas did not select it');
    check((await page.textContent('#sel-id')).trim() === 'a', 'the side panel does not show the selected UAV');
    await page.evaluate(() => { document.querySelector('aside').scrollTop = 0; });
    await page.screenshot({ path: path.join(outDir, `replay-${name}.png`) });
    noProblems('while playing');
  } finally {
    await page.close();
  }
}

// A study's index.html: it shows the figures and links replays; following the first replay
// link must open a working viewer.
async function checkIndex(context, file) {
  const page = await context.newPage();
  const problems = watch(page);
  try {
    await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: 'load' });
    const links = await page.locator('a.replay').count();
    check(links > 0, 'index.html links no replay');
    const images = await page.evaluate(() =>
      [...document.images].filter((img) => img.complete && img.naturalWidth > 0).length);
    check(images > 0, 'index.html shows no figure');
    await Promise.all([page.waitForNavigation({ waitUntil: 'load' }), page.locator('a.replay').first().click()]);
    await page.waitForFunction(() => window.uavcaViewer !== undefined, null, { timeout: 5000 });
    const error = await page.evaluate(() => window.uavcaViewer.error && window.uavcaViewer.error());
    check(!error, `the linked replay shows an error: ${error}`);
    check((await page.evaluate(() => window.uavcaViewer.uavCount())) > 0, 'the linked replay has no UAV');
    await page.click('#play');
    await page.waitForTimeout(600);
    check((await displayedSeconds(page)) > 0, 'the linked replay does not play');
    check(problems.length === 0, `index and replay: ${problems.join('; ')}`);
    await page.screenshot({ path: path.join(outDir, 'index-replay.png') });
  } finally {
    await page.close();
  }
}

const replays = [
  { name: 'none', file: noneHtml, crashes: 1, screenshotAt: 29.6 },
  { name: 'astar', file: astarHtml, crashes: 0, screenshotAt: 30 },
];
mkdirSync(outDir, { recursive: true });
const profile = mkdtempSync(path.join(tmpdir(), 'uavca-chromium-'));
let passed = 0, failed = 0, context = null;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, args: ARGS,
    viewport: { width: 1280, height: 800 }, timeout: 20000,
  });
  for (const r of replays) {
    try {
      await checkReplay(context, r.file, r);
      passed++;
      console.log(`ok   replay-${r.name}: ${r.file}`);
    } catch (e) {
      failed++;
      console.log(`FAIL replay-${r.name}: ${e instanceof Failure ? e.message : (e && e.message) || e}`);
    }
  }
  if (indexHtml) {
    try {
      await checkIndex(context, indexHtml);
      passed++;
      console.log(`ok   study-index: ${indexHtml}`);
    } catch (e) {
      failed++;
      console.log(`FAIL study-index: ${e instanceof Failure ? e.message : (e && e.message) || e}`);
    }
  }
} catch (e) {
  failed = replays.length + (indexHtml ? 1 : 0) - passed;
  console.log(`FAIL cannot run chromium (${CHROMIUM}): ${(e && e.message) || e}`);
} finally {
  if (context) await context.close().catch(() => {});
  rmSync(profile, { recursive: true, force: true });
}
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
