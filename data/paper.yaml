# The paper's numbers, once (../shared/paper/hinst-paper.txt; SPEC.md section 9). Each row is a
# row of the README's results table: `hinst report` fills "this reproduction" from the values
# JSON the row's notebook wrote in its last full run (figures/values/NN.json, key `key`).
# `paper` is the paper's statement as printed; "(not in the paper)" for our additions.
rows:
  - key: signals
    what: typical signals (Fig. 3B)
    paper: "contact: both rise; disengage: both fall; slip: interface up sharply, pressure moderate; maintain: flat"
    notebook: "01"
  - key: thresholds
    what: thresholds from one-object learning (Fig. S5)
    paper: both above 3 sigma of the no-contact noise; crossed within 0.1 s of contact
    notebook: "02"
  - key: hinst_success
    what: 55-object pickup, Hinst (Fig. 4A)
    paper: "97.2 %"
    notebook: "03"
  - key: fixed_success
    what: 55-object pickup, pre-defined fixed force
    paper: "68.0 %"
    notebook: "03"
  - key: hinst_time
    what: time per pickup, Hinst
    paper: 5-7 s
    notebook: "03"
  - key: success_by_grasp
    what: Hinst success per grasp type (pinch, fingertip, wrap, edge)
    paper: (not in the paper)
    notebook: "03"
  - key: out_of_reach
    what: objects outside the hand's reach (rule of hinst/reach.py)
    paper: (not in the paper)
    notebook: "03"
  - key: hinst_not_always
    what: catalog objects within reach Hinst did not pick in every trial, and how those trials ended
    paper: (not in the paper)
    notebook: "03"
  - key: romano_success
    what: Romano et al. 2011 style peer
    paper: (not in the paper)
    notebook: "04"
  - key: slippery_heavy
    what: slippery / heavy objects, Hinst vs fixed
    paper: fixed fails mostly on these
    notebook: "04"
  - key: best_fixed
    what: the best single fixed grip of the sweep
    paper: (implied) none serves every object
    notebook: "04"
  - key: crushing
    what: crushing, Hinst and the fixed grips
    paper: fixed force crushes fragile ones (the paper box)
    notebook: "04"
  - key: faults
    what: Hinst with a dead sensor / 3x noise / 0.2 s dropout / a push in transport
    paper: (not in the paper)
    notebook: "04"
  - key: push_margin
    what: the push in transport, by whether the grip's friction (friction x the grip at the push) exceeds the shove
    paper: (not in the paper)
    notebook: "04"
  - key: generated
    what: random new objects within reach, Hinst vs fixed
    paper: (not in the paper)
    notebook: "04"
  - key: generated_not_always
    what: random new objects within reach Hinst did not pick in every trial, and how those trials ended
    paper: (not in the paper)
    notebook: "04"
  - key: tongs_runs
    what: tongs, the three typical outcomes (Fig. S6)
    paper: success; failed to release; tongs dropped
    notebook: "05"
  - key: vt
    what: teaching with tongs, VT (Fig. 5B i)
    paper: 80 / 60 / 20 %
    notebook: "06"
  - key: vht
    what: teaching with tongs, VHT
    paper: 100 / 100 / 80 %
    notebook: "06"
  - key: release_by_contact_grip
    what: VHT runs that picked the lemon, by whether they released it, against the grip their squeeze reached
    paper: (not in the paper)
    notebook: "06"
  - key: vhp_after_vht
    what: practice, VHP after VHT (Fig. 5B ii)
    paper: 100 / 93 / 73 %
    notebook: "07"
  - key: vhp_after_vt
    what: practice, VHP after VT
    paper: 100 / 0 / - %
    notebook: "07"
  - key: planner
    what: commands understood and planned (data/commands.yaml)
    paper: (the breakfast request is planned)
    notebook: "08"
  - key: service
    what: the service in the simulated room (Fig. 6)
    paper: carried out
    notebook: "08"
  - key: new_objects
    what: held-out objects of my own (data/new_objects), within reach, Hinst vs fixed
    paper: (not in the paper)
    notebook: "04"
  - key: new_objects_by_batch
    what: held-out objects within reach, batch by batch, in the code of the last full run (data/new_objects_batches.yaml says when each batch was written, how it was first run and what was looked at since), Hinst vs fixed
    paper: (not in the paper)
    notebook: "04"
  - key: new_objects_not_always
    what: held-out objects within reach Hinst did not pick in every trial, and how those trials ended
    paper: (not in the paper)
    notebook: "04"
  - key: disturb
    what: the disturbance check of dexterous-grasp benchmarks (--disturb), Hinst vs fixed
    paper: (not in the paper)
    notebook: "04"
