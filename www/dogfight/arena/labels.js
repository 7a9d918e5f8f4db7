// @ts-check
/**
 * Where the arena's labels go: a collision pass over label boxes (screen px) that puts
 * the labels beside the aircraft (bank tags, the range, YOU) clear of the glyphs and
 * of each other. Pure: the painter measures the texts and draws where it is told.
 */

/** Half the size of the box an aircraft's glyph takes, CSS px (nose 13, wings 12). */
const GLYPH_HALF = 13;
/** The height of a label's box (the 12 px font with its halo), CSS px. */
const LABEL_H = 14;

/**
 * Places labels so that none covers another or an obstacle: each label in turn (their
 * order is their priority) takes the first of its candidate centres whose box is
 * clear of the obstacles and of the labels placed before it, else the candidate whose
 * box covers the least of them (a label is always drawn).
 * @param {number[][]} obstacles boxes [x0, y0, x1, y1] no label should cover
 * @param {Array<{ w: number, h: number, at: number[][] }>} labels each one's size and
 *   candidate centres, best first
 * @returns {number[][]} each label's box, in the order given
 */
export function placeLabels(obstacles, labels) {
  const taken = [...obstacles];
  return labels.map(({ w, h, at }) => {
    let best = null;
    let least = Infinity;
    for (const [x, y] of at) {
      const box = [x - w / 2, y - h / 2, x + w / 2, y + h / 2];
      const covered = taken.reduce((sum, b) => sum + overlap(box, b), 0);
      if (covered < least) [best, least] = [box, covered];
      if (covered === 0) break;
    }
    const placed = best ?? [0, 0, 0, 0];
    taken.push(placed);
    return placed;
  });
}

/** The area two boxes share. @param {number[]} a @param {number[]} b */
function overlap(a, b) {
  return Math.max(0, Math.min(a[2], b[2]) - Math.max(a[0], b[0])) * Math.max(0, Math.min(a[3], b[3]) - Math.max(a[1], b[1]));
}

/** The centre of a box. @param {number[]} box @returns {[number, number]} */
export const centre = (box) => [(box[0] + box[2]) / 2, (box[1] + box[3]) / 2];

/**
 * Where the labels beside the aircraft go, clear of both glyphs and of each other
 * (close aircraft put them on top of one another): each bank tag behind its tail, or
 * beside it; the YOU mark above its aircraft, or below or beside it; the range label
 * beside the range line's midpoint, or further out on either side.
 * @param {number[][]} pts both aircraft on screen
 * @param {number[]} headings both glyphs' rotations on screen (rad; the nose points along
 *   (cos, sin))
 * @param {Array<number | null>} tagWidths each bank tag's text width, null without one
 * @param {number} rangeWidth the range label's text width
 * @param {number} you the aircraft marked YOU (1 or 2), 0 for none
 * @param {number} youWidth the YOU mark's text width
 * @returns {{ tags: Array<number[] | null>, range: number[], you: number[] | null, obstacles: number[][] }}
 *   the labels' boxes, and every box the time stamps must not cover (glyphs and labels)
 */
export function placeAircraftLabels(pts, headings, tagWidths, rangeWidth, you, youWidth) {
  const glyphs = pts.map(([x, y]) => [x - GLYPH_HALF, y - GLYPH_HALF, x + GLYPH_HALF, y + GLYPH_HALF]);
  /** @type {Array<{ w: number, h: number, at: number[][] }>} */
  const labels = [];
  const tagOf = [-1, -1];
  for (let k = 0; k < 2; k++) {
    const w = tagWidths[k];
    if (w === null || w === undefined) continue;
    const [sx, sy] = pts[k];
    const box = { w: w + 4, h: LABEL_H };
    const at = [];
    for (const further of [0, LABEL_H]) {
      for (const turn of [0, Math.PI / 4, -Math.PI / 4, Math.PI / 2, -Math.PI / 2]) {
        const [c, s] = [-Math.cos(headings[k] + turn), -Math.sin(headings[k] + turn)];
        // Just clear of its own glyph that way (and never nearer than the usual 26 px).
        const r = Math.max(26, Math.min((GLYPH_HALF + box.w / 2) / Math.abs(c), (GLYPH_HALF + box.h / 2) / Math.abs(s))) + 1 + further;
        at.push([sx + r * c, sy + r * s]);
      }
    }
    tagOf[k] = labels.push({ ...box, at }) - 1;
  }
  let youAt = -1;
  if (you) {
    const [sx, sy] = pts[you - 1];
    const above = sy - 24 < 44 ? [[sx, sy + 26], [sx, sy - 24]] : [[sx, sy - 24], [sx, sy + 26]];
    const side = youWidth / 2 + GLYPH_HALF + 4;
    youAt = labels.push({ w: youWidth + 4, h: LABEL_H, at: [...above, [sx + side, sy], [sx - side, sy]] }) - 1;
  }
  const [[x1, y1], [x2, y2]] = pts;
  const len = Math.hypot(x2 - x1, y2 - y1);
  // Perpendicular to the range line (any direction when the aircraft coincide).
  const [nx, ny] = len > 0 ? [-(y2 - y1) / len, (x2 - x1) / len] : [0, 1];
  const [mx, my] = [(x1 + x2) / 2, (y1 + y2) / 2];
  const rangeAt = [12, -12, 24, -24, 36, -36, 48, -48].map((d) => [mx + nx * d, my + ny * d]);
  const rangeIndex = labels.push({ w: rangeWidth + 4, h: LABEL_H, at: rangeAt }) - 1;
  const boxes = placeLabels(glyphs, labels);
  return {
    tags: tagOf.map((i) => (i < 0 ? null : boxes[i])),
    range: boxes[rangeIndex],
    you: youAt < 0 ? null : boxes[youAt],
    obstacles: [...glyphs, ...boxes],
  };
}
