# The held-out objects of data/new_objects/, batch by batch: when each batch was written and how
# it was first run (data/new_objects/README.md tells the story). Read by
# hinst.held_out.load_batches; every object of data/new_objects/ is in exactly one batch.
#
# first_run: what first ran the batch. note: what was done with its objects since, as recorded
# (an object traced, or on which a grasp rule was found, is no longer unseen in the strict sense).
# Add a batch here when you add objects; never move an object between batches.
batches:
  - name: "1"
    written: "2026-12-17"
    first_run: with the grasp repertoire
    note: >-
      Since looked at while the grasp rule changed: the cereal box, the marker and the pen (rules
      found on them), and others traced since (README of data/new_objects).
    objects: [apple, bean_can, cereal_box, chocolate_bar, eraser, foam_ball_20cm, hardback_book,
              jam_jar, kitchen_sponge, marker, milk_carton_1l, mug, pen, phone]
  - name: "2"
    written: "2026-12-17"
    first_run: the full reproduction, with no change to the code after it
    note: >-
      Some were traced since (the soap bar); the soap bar was among the low wide boxes the
      thumb-at-touch rule was found on (GraspConfig.box_thumb_at_touch).
    objects: [glue_stick, paperback_book, plush_toy, soap_bar, tv_remote, walnut,
              water_bottle_500ml]
  - name: "3"
    written: "2026-12-18"
    first_run: hinst benchmark --objects on the two, with no change to the code after it
    note: >-
      The AA cell was traced since, and a grasp tried on it was not adopted. It was traced
      again on 2026-12-18 (seed 0: pinched from above, not lifted); no rule was made.
    objects: [pencil, aa_battery]
  - name: "4"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at 76dd5c6 (notebook 04); the pickups there behave as at b31f66d,
      where the batch was committed (every study of the older objects equal trial by trial)
    note: >-
      After the first run the deck of cards and the lip balm (0 of 10 each) were traced; the
      side wrap's reach rule (GraspConfig.wrap_max_reach_miss_m) was found on the lip balm, and
      the thumb-at-touch rule for a box pinched from above (GraspConfig.box_thumb_at_touch) on
      the deck of cards and the hockey puck (with the fifth batch's matchbox and tealight).
      On 2026-12-18 the fingertip pinch at 3/4 of a flat-topped lump's height was probed on the
      dice and the lip balm (its first version lost two dice trials) before its bounded version
      was adopted (see the seventh batch).
    objects: [cd_case, deck_of_cards, dice_16mm, golf_ball, hockey_puck, lip_balm, shampoo_bottle,
              stress_ball, toilet_roll, tuna_can, wallet]
  - name: "5"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at 6210bf4, the commit that added the batch (notebook 04), after
      the side wrap's reach rule, with no change to the code after it
    note: >-
      The matchbox was traced after the first run, and the thumb-at-touch rule for a box
      pinched from above (GraspConfig.box_thumb_at_touch) was found on it, the tealight and the
      puzzle cube, with the fourth batch's low boxes.
    objects: [deodorant_spray, juggling_ball, ketchup_bottle, kiwi_fruit, matchbox, puzzle_cube,
              sticky_note_pad, tealight_candle, wooden_block, yogurt_pot]
  - name: "6"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at the commit after the one that added the batch (notebook 04):
      the thumb held at the touch for a box pinched from above (GraspConfig.box_thumb_at_touch),
      found on the fourth and fifth batches' low boxes before this batch was written
    note: >-
      After the first run the batch was run once more with that rule off (Hinst, 10 trials
      each: the same outcomes but one D cell trial, lost without it) and the D cell was traced
      (seed 0); the rule that brings the fingers' row in for a retry's pinch of a thing
      shorter than it (GraspConfig.narrow_spread_m) was found on the D cell. The glass marble
      was traced too (its contacts above its equator; the grip's slow rise after a slip never
      read as a positive change, so the arm never lifted); no rule was found on it.
      Later the tablet was traced (seed 0: lifted 11-12 cm in the edge pinch, its grasp read
      unstable again after each of several slips as it tipped up, until the lift's wait for a
      stable grasp ran out; with a 10 s wait instead of 4 it still slipped in seeds 0-3) and
      the glass marble again (seed 0). Two scratch rules were probed and not adopted: a faster
      grip ramp while an increase is not felt (on the tablet, seeds 0-3: 0 of 4 either way),
      and the first version of the fingertip pinch at 3/4 of a flat-topped lump's height (on
      the 9 V battery and the wine cork, seeds 0-9: 9 and 10 of 10 either way); its bounded
      version, adopted later (see the seventh batch), leaves their grasps as they were.
      On 2026-12-25 the tablet was traced again (Hinst and a constant gain of 3 N m/rad, seed
      0, contacts in its own frame) and run with constant grips (benchmarks/edge_heavy.py):
      not held at any gain, so the edge pinch's hold was measured on plates
      (benchmarks/edge_hold.py) and the reach rule now names it too heavy for the edge pinch
      (hinst.reach.HandReach.max_edge_squeeze_n): for that rule this batch is no longer unseen.
    objects: [battery_9v, bread_roll, d_battery, glass_marble, grapefruit, passport,
              rolled_socks, tablet, tomato_tin, wine_cork]
  - name: "7"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at e703491, the commit that added the batch (notebook 04; the run
      committed as 029d0e7), after the narrow-row retry rule (GraspConfig.narrow_spread_m)
      found on the sixth batch's D cell, with no change to the code after it
    note: >-
      Not looked at before its first run. After it, the grasps planned for one seed each of the
      wooden ruler, the LEGO brick, the marshmallow and the cork coaster were printed with what
      the camera saw (no trace, no rule): the ruler, 6 mm thick, is seen 10 mm tall, so not
      flat, and is pinched from above with the fingertips' centres 12.5 mm up, over its top;
      the LEGO brick (11.4 mm) likewise. Later the cork coaster was traced (seed 1: in the edge
      pinch of its 5 mm the touch faded below the pressure threshold) and the ruler's plans
      printed again (pushed broadside, 2 mm of its width overhangs); two rules were found on
      them, the edge pinch's least squeeze (GraspConfig.edge_min_squeeze_m) and the strip
      taken at the edge like a stick (hinst.grasp.is_a_stick), so for those rules the batch is
      no longer unseen. Later (2026-12-18) the ruler, the LEGO brick and the C cell were traced
      (the ruler, seed 0: lifted 14 cm, then lost in the lift, and the retries' drags did not
      bring it over the edge; the C cell, seeds 2 and 4: the fingertip pinch at half its
      height let go at lift-off). The sixth batch's faster ramp was probed on the ruler and the
      C cell (seeds 0-3: no change) and not adopted. The fingertip pinch at 3/4 of a
      flat-topped lump's height was probed on the C cell and the marshmallow (seeds 0-9: the C
      cell 2 -> 5 of 10, the marshmallow 8 -> 8; the fourth batch's dice 10 -> 8 and the tenth's
      bottle cap 10 -> 0, pinched at its top edge); bounded to at least 1.6 cm under the top it
      was probed again (the C cell 2 -> 6, the marshmallow 8 -> 9, the ninth batch's thread
      spool and the catalog's two building blocks 10 -> 10, the fourth batch's lip balm 7 -> 7)
      and adopted (GraspConfig.fingertip_above_centre); for it the batch is no longer unseen,
      and the eleventh batch was written after it.
    objects: [avocado, butter_block, c_battery, cork_coaster, lego_brick, lemon, marshmallow,
              soda_can, squash_ball, wooden_ruler]
  - name: "8"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at 28d8ca1, the commit that added the batch (notebook 04; the run
      committed as 59ff524), after the edge pinch's least squeeze and the strip rule found on
      the seventh batch, with no change to the code after it
    note: >-
      Not looked at before its first run. After it the failure counts of the stored run were
      read (the tumbler and the pillar candle, pinched from the side, dropped in 7 and 6 of 10
      trials; the chopstick not lifted in 10), and a scratch rule made on them, a wrap from
      the side for a cup of more than 400 cm3 of visible volume, was probed (Hinst, 10 trials
      each: the tumbler 3 -> 10, the candle 4 -> 10; the catalog's plastic cup 10 -> 0) and not
      adopted; for such a rule the batch is no longer unseen. Later the tumbler was traced
      (seeds 0-9: pinched at the fingertips' full depth it moved 35-37 mm along the squeeze
      axis and 18-22 mm towards the palm as its weight came on, in half its trials) and the
      side pinch held at the palm (GraspConfig.side_pinch_at_palm) was found on it; the
      chopstick was traced (seed 0: its pads touched it at 0.09 N at most) and the reach rule's
      "too thin" was found on it. For those two rules the batch is no longer unseen.
    objects: [audio_cassette, cherry_tomato, chopstick, cricket_ball, drinking_glass,
              house_brick, pillar_candle, slim_remote, wall_tile, yarn_ball]
  - name: "9"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at 65ec6a0 (notebook 04), after the side pinch held at the palm and
      the reach rule's "too thin", both found on the eighth batch; the batch was added at
      a0c2b0a, and the two commits after it keep the calibration cups' pickups in the precision
      pinch (ccc6caa) and change comments (65ec6a0): the benchmark's pickups as at a0c2b0a
    note: >-
      Written to test those two rules and the rest on objects nobody had looked at: cups of
      every weight taken from the side (a teacup, an espresso cup, a jar candle, a paper hot
      cup with 200 ml of coffee, fragile), tall heavy and slippery ones (a pint glass, a steel
      vacuum flask, a spice jar), a soft hollow ball (a bath duck), a box lying (a whiteboard
      eraser) and a small standing spool. Not looked at before its first run. On 2026-12-18
      the thread spool was among the objects the fingertip pinch above the centre of mass was
      probed on before it was adopted (see the seventh batch).
    objects: [coffee_cup_full, espresso_cup, jar_candle, pint_glass, rubber_duck, spice_jar,
              tea_cup, thermos_flask, thread_spool, whiteboard_eraser]
  - name: "10"
    written: "2026-12-18"
    first_run: >-
      hinst benchmark --objects on the batch alone (Hinst and fixed, 10 trials each) at dd03631,
      the commit that added it (Hinst 90 of 100, fixed 24 of 100; that store was scratch, not
      kept); then the full reproduction after the calibration was refreshed (new thresholds in
      data/thresholds.json, the tongs criterion refitted: every pickup's thresholds changed), no
      grasp rule changed
    note: >-
      Written with no change to the code since the ninth batch's first run, to put the held-out
      estimate on more objects of every class: flat things (a pocket calculator, a glazed
      saucer, a cereal bar), heavy ones (a beer bottle, a jar of honey, a bag of rice), small
      ones (a chestnut, a bottle cap), a large box (tissues) and a soft fruit (a clementine).
      Not looked at before its first run. After it the tissue box (seed 4, slid in the wrap as
      it was lifted and was pushed into the table as it was set down) and the honey jar (seed
      0, lost from the side pinch, fell over, then wrapped lying in the retries) were traced;
      no rule was made. Later the tissue box was traced again (seed 2: it slid down in the wrap during
      the carry and was dropped); the sixth batch's scratch rules were probed on it (the
      faster ramp, seeds 0-3: 1 -> 2 of 4; not adopted) and the bottle cap was among the
      objects the fingertip pinch above the centre of mass was probed on (its first version
      pinched the cap at its top edge, 10 -> 0 of 10, which led to the bound under the top of
      the version adopted; see the seventh batch).
    objects: [beer_bottle, bottle_cap, chestnut, clementine, granola_bar, honey_jar,
              pocket_calculator, rice_bag, saucer, tissue_box]
  - name: "11"
    written: "2026-12-18"
    first_run: >-
      the full reproduction at 6ebf788, the commit that added the batch (notebook 04), after
      the fingertip pinch held above a flat-topped lump's centre of mass
      (GraspConfig.fingertip_above_centre, found on the seventh batch's C cell); since then no
      grasp rule changed, only the judge's label of a never-lifted object that ended off the
      table (see the note)
    note: >-
      Written after that rule to test it and the rest on objects nobody had looked at: small
      standing things it applies to (a nail polish bottle, an empty film canister), small ones
      it does not (a hazelnut, a USB stick lying), flat things (a DVD case, an A6 notepad),
      heavy ones (a desk stapler, a ceramic ramekin), a large box (an empty shoe box) and a soft
      fruit (a peach, with a published bruise load). Not looked at before its first run. After
      it the shoe box (0 of 10, judged not lifted, with the largest peak grip in the store) was
      traced (seed 0): it fell off the table as the palm pushed it to the edge. That led to the
      judge's fell_off_table for an object never lifted that ended an attempt off the table
      (4f1fc6c); no grasp rule was made. On 2026-12-25 the shoe box was traced again (seed 0,
      with the object's pose): it was not the palm's push that put it off the table but the
      hand's moves after it, straight from where it looked from, which passed the palm through
      the top of the 11.5 cm box on the way to the second push (up to 280 N) and the thumb
      through its front on the way to the edge pinch. A version that goes over the start first
      kept it on the table (9 -> 1 of 10 off it) but picked it in none (11.5 cm leaves about 1
      mm between the open thumb and the fingers' pads), and on 22 flat objects (10 seeds) it
      picked 182 of 220 against 186: not adopted. The same day the fingertip pinch's resume
      rule (PickupConfig.fingertip_resume_after_stable_s) was found on the seventh batch's C
      cell and probed on the hazelnut, the nail polish bottle and the film canister (see the
      twelfth batch): for it this batch is no longer unseen.
    objects: [dvd_case, film_canister, hazelnut, nail_polish_bottle, notepad_a6, peach, ramekin,
              shoe_box, stapler, usb_stick]
  - name: "12"
    written: "2026-12-25"
    first_run: >-
      the full reproduction at the commit that added the batch (notebook 04), after the
      fingertip pinch's resume rule (PickupConfig.fingertip_resume_after_stable_s) and the retry
      loop's stop on what the camera sees (hinst.grasp.seen_on_the_table)
    note: >-
      Written after that rule to test it and the rest on objects nobody had looked at: small
      standing things it applies to (a chess pawn, a lipstick), small round ones (a bulb of
      garlic, a plum, soft), flat things (an A5 sketchbook, a beech chopping board of 630 g, a
      boxed jigsaw too wide to straddle either way, taken across its 5 cm), a heavy jar (peanut
      butter), a heavy slippery ball (a snooker ball) and a shot glass. Numbers are estimates
      from typical sizes and materials' densities, said so in each basis, but for the
      sketchbook's ISO 216 size, the snooker ball's rule diameter and the plum's USDA size and
      weight. Not looked at before its first run. The rule was found on the seventh batch's C
      cell (traced, seed 1) and probed, before it was adopted, on ten held-out objects of the
      first, fourth, sixth, seventh, tenth and eleventh batches (the eraser; the dice and the
      lip balm; the D cell and the glass marble; the C cell; the bottle cap; the film canister,
      the hazelnut and the nail polish bottle) and on the tissue box: for it those batches are
      no longer unseen.
      After its first run the chopping board and the jigsaw box were traced (Hinst, seeds 0
      and 2) and run with constant grips (benchmarks/edge_heavy.py, seeds 0-3): the jigsaw box
      was picked in 4 of 4 trials at a constant 3 N m/rad and in none by Hinst, the chopping
      board in none at any gain. The edge pinch's hold measured on plates then named the
      chopping board too heavy for the edge pinch (hinst.reach.HandReach.max_edge_squeeze_n):
      for that rule this batch is no longer unseen.
    objects: [chess_pawn, cutting_board, garlic_bulb, jigsaw_box, lipstick, peanut_butter_jar,
              plum, shot_glass, sketchbook_a5, snooker_ball]
  - name: "13"
    written: "2026-12-25"
    first_run: >-
      the full reproduction at the commit that added the batch (notebook 04), after the reach
      rule's bound for the edge pinch (hinst.reach.HandReach.max_edge_squeeze_n)
    note: >-
      Written after that rule to test it and the rest on objects nobody had looked at: flat
      things (a 13-inch laptop, a cork place mat, a paper plate), a stick (a toothbrush), a
      small low cube (a sugar cube), lumps (a computer mouse, an onion), a cup-shaped thing (a
      terracotta flower pot), a heavy lying cylinder (a 0.5 kg hand weight) and a soft one (a
      bagel). Numbers are estimates from typical sizes and materials' densities, said so in
      each basis, but for the laptop's and the mouse's makers' specifications and the onion's
      and the bagel's USDA sizes and weights. Not looked at before its first run. After it the
      sugar cube, never picked, was run at constant grips with the other low boxes never picked
      (scratch, seeds 0-3): 1 of 4 trials at 1 N m/rad and 1 of 4 at 3 N m/rad, against 0 of 4
      for the LEGO brick and the USB stick at either gain and 4 of 4 for the 12 mm eraser at 3.
      No rule was made.
    objects: [bagel, computer_mouse, dumbbell_0_5kg, flower_pot, laptop_13in, onion, paper_plate,
              place_mat, sugar_cube, toothbrush]
