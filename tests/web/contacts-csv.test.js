// Info's per-contact table's CSV (web/app/ui/info-contacts.js contactsCsv) on the real running
// trial opened as the page opens it (state/open-model.js, which asks the C++ for the plates'
// contacts): `sixdof contacts`'s header, the Right plate's 29 contacts with numpy's figures
// (tests/data/golden/analysis/plates.json, scripts/make-plates-golden.py), the BW columns empty
// without a body weight, and a name with a comma or a quote quoted.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { openModel } from '../../web/app/state/open-model.js';
import { contactsCsv } from '../../web/app/ui/info-contacts.js';
import { dataDir } from './helpers.js';
import { plateFile } from './synthetic-plate.js';

const golden = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/plates.json'), 'utf8'));
const RUN = 'qtm-running-JDX_S999_run_0021';
const file = (name) => new File([readFileSync(join(dataDir, 'samples', name))], name);
const close = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));

describe('contactsCsv', () => {
  it("writes the running trial's contacts as sixdof contacts does, with numpy's figures", async () => {
    const model = await openModel([file(`${RUN}_f_1.tsv`), file(`${RUN}_f_2.tsv`)]);
    const [header, ...lines] = contactsCsv(model).trim().split('\n');
    expect(header).toBe('file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,time_to_peak_s,impulse_Ns,first_peak_N,' +
      'first_peak_time_s,loading_rate_N_s,loading_rate_max_N_s,loading_rate_BW_s,loading_rate_max_BW_s');
    const rows = lines.map((l) => l.split(','));
    const want = golden.running.plates[1].contacts;
    expect(rows).toHaveLength(29); // the empty Left plate has none
    rows.forEach((x, i) => {
      const w = want[i];
      expect(x.slice(0, 3)).toEqual([`${RUN}_f_2.tsv`, 'Right', String(i + 1)]);
      const pairs = [[3, w.start], [4, w.end], [5, w.duration], [6, w.peak], [8, w.time_to_peak], [9, w.impulse], [10, w.first_peak],
        [11, w.first_peak_time], [12, w.loading_rate], [13, w.loading_rate_max]];
      for (const [col, value] of pairs) expect(close(Number(x[col]), value), `contact ${i + 1} column ${col}: ${x[col]} vs ${value}`).toBe(true);
      expect([x[7], x[14], x[15]]).toEqual(['', '', '']); // no body weight in the viewer yet
    });
  });

  it('quotes a plate name the file gives with a comma and a quote', async () => {
    const name = 'Plate "A", <b>left</b>';
    const model = await openModel(new File([plateFile({ name })], 'odd_f_1.tsv'));
    const lines = contactsCsv(model).trim().split('\n');
    expect(lines).toHaveLength(2);
    expect(lines[1].startsWith('odd_f_1.tsv,"Plate ""A"", <b>left</b>",1,')).toBe(true);
  });
});
