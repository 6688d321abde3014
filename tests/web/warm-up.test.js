// The warm-up capture (web/app/scene/warm-up.js) is a capture the model takes like any: one item
// of each kind the 3D view draws (bodies: as many as a swarm's), each tracked, so that each kind's
// materials are made and drawn.
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../web/app/state/model.js';
import { warmCapture } from '../../web/app/scene/warm-up.js';
import { SWARM_FROM } from '../../web/app/scene/bodies.js';

describe('warm-up capture', () => {
  it("gives a swarm's tracked bodies, a marker, a skeleton segment and a force plate, and no channel of its own", () => {
    const model = buildModel(warmCapture(), { name: 'warm-up' });
    const types = model.items.map((it) => it.type).sort();
    expect(types).toEqual([...Array(SWARM_FROM).fill('body'), 'marker', 'plate', 'segment']);
    for (const it of model.items) expect(it.tracked, it.type).toBe(2);
    expect(model.frames).toBe(2);
    expect(model.frequency).toBe(100);
  });
});
