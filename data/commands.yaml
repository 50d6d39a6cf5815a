# Commands for scoring the task planner (hinst.tasks.score.score_planner; paper section 2.4 and
# Experimental Section "Task Planning and Task Graph"). Written by hand before the scores were
# looked at; a command that fails is a finding, do not tune the expectation to pass.
#
# Each entry:
#   text      the command as a person would say it
#   tasks     the task(s) of data/task_graph.yaml the plan should realise, in order
#   objects   the objects the command names (what the parser should find)
#   uses      optional: objects every correct plan uses (default: objects that can be picked up,
#             plus prefer)
#   steps     optional: calls that must appear in the plan, as text (e.g. "pick(egg)")
#   prefer    optional: the food preference given with the command (like --prefer)
#   answers   optional: what a scripted human answers, in order, when the planner asks
#   help      true: the graph does not cover the command; with no answers the planner must
#             raise NeedHelp, with answers it must learn the human's plan
commands:
# --- breakfast service (paper 2.4, Fig. 6B) -----------------------------------------------
- text: serve me breakfast
  prefer: [cake, egg, orange]
  tasks: [serve_breakfast]
  objects: []
  uses: [cake, egg, orange, tongs, human, plate]
  steps: ["skill:tongs_pick(cake, tool=tongs)", "pick(egg)", "pick(orange)", "move_hand(human)"]
- text: I'm hungry, serve me breakfast
  prefer: [cake]
  tasks: [serve_breakfast]
  objects: []
  steps: ["skill:tongs_pick(cake, tool=tongs)", "place(cake, plate, tool=tongs)"]
- text: Could you please make me breakfast?
  answers: [an egg and an orange, please]
  tasks: [serve_breakfast]
  objects: []
  uses: [egg, orange]
- text: serve me some cake and two eggs for breakfast
  tasks: [serve_breakfast]
  objects: [cake, egg]
- text: I'd like my morning meal, please
  prefer: [bread, orange]
  tasks: [serve_breakfast]
  objects: []
  steps: ["skill:tongs_pick(bread, tool=tongs)", "pick(orange)"]
- text: Would you serve the guest breakfast
  prefer: [egg]
  tasks: [serve_breakfast]
  objects: [human]
  uses: [egg, human]

# --- delivering (bring / fetch / give / hand) ---------------------------------------------
- text: bring me two eggs and an orange
  tasks: [deliver]
  objects: [egg, orange]
  steps: ["pick(egg)", "pick(orange)", "hand_over(orange, human)"]
- text: Can you get me a slice of bread?
  tasks: [deliver]
  objects: [bread]
  steps: ["skill:tongs_pick(bread, tool=tongs)"]
- text: fetch me the kettle
  tasks: [deliver]
  objects: [pitcher]
- text: give the guest a cup of water
  tasks: [deliver]
  objects: [human, water_cup]
  steps: ["hand_over(water_cup, human)"]
- text: I want an orange
  tasks: [deliver]
  objects: [orange]
- text: please take the egg to my grandma
  tasks: [deliver]
  objects: [egg, human]
  steps: ["hand_over(egg, human)"]

# --- pouring water (paper 2.4, Fig. 6A) ---------------------------------------------------
- text: pour me a glass of water
  tasks: [pour_water]
  objects: [water_cup]
  uses: [pitcher, cup]
  steps: ["pour(pitcher, cup)"]
- text: pour water into the cup
  tasks: [pour_water]
  objects: [cup]
  uses: [pitcher, cup]
- text: would you mind pouring some water into my mug
  tasks: [pour_water]
  objects: [water_cup, cup]
  uses: [pitcher, cup]
  steps: ["pour(pitcher, cup)"]
- text: fill the glass with water from the jug
  tasks: [pour_water]
  objects: [cup, water_cup, pitcher]
  uses: [pitcher, cup]

# --- medicine (paper 2.4) -------------------------------------------------------------------
- text: hand me my pills
  tasks: [deliver_medicine]
  objects: [medicine_box]
  steps: ["hand_over(medicine_box, human)"]
- text: please deliver the box of medicine
  tasks: [deliver_medicine]
  objects: [medicine_box]
- text: could you bring me my medication
  tasks: [deliver_medicine]
  objects: [medicine_box]
- text: it's time for my meds
  tasks: [deliver_medicine]
  objects: [medicine_box]
- text: Robot, bring the boxes of medicine to the patient
  tasks: [deliver_medicine]
  objects: [medicine_box, human]

# --- tidying and sorting (paper Discussion, Movie S7) --------------------------------------
- text: could you tidy the table
  tasks: [tidy_table]
  objects: [table]
  uses: [cup, plate, tray, shelf]
- text: clean up the dishes
  tasks: [tidy_table]
  objects: [plate]
  steps: ["place(plate, shelf)"]
- text: sort the objects on the table
  tasks: [tidy_table]
  objects: [table]

# --- single primitives-level tasks ----------------------------------------------------------
- text: pick up the cake
  tasks: [pick_up]
  objects: [cake]
  steps: ["pick(tongs)", "skill:tongs_pick(cake, tool=tongs)"]
- text: grab the pieces of cake
  tasks: [pick_up]
  objects: [cake]
- text: put the cake on the plate
  tasks: [place]
  objects: [cake, plate]
  steps: ["place(cake, plate, tool=tongs)"]
- text: where are my pills?
  tasks: [locate]
  objects: [medicine_box]
  steps: ["visual_locate(medicine_box)"]
- text: find the tongs
  tasks: [locate]
  objects: [tongs]
- text: come here
  tasks: [approach]
  objects: []
  steps: ["approach(human)"]
- text: carry the tray to the table
  tasks: [transport]
  objects: [tray, table]
  steps: ["pick(tray)", "move_hand(table)"]
- text: hand over the mug
  tasks: [hand_over]
  objects: [cup]
  steps: ["hand_over(cup, human)"]

# --- two tasks in one command --------------------------------------------------------------
- text: pour water and then bring me my pills
  tasks: [pour_water, deliver_medicine]
  objects: [medicine_box]
  uses: [pitcher, cup, medicine_box]
- text: Could you serve breakfast and then tidy up the table?
  prefer: [egg]
  tasks: [serve_breakfast, tidy_table]
  objects: [table]
  uses: [egg, cup, plate, tray]

# --- not in the graph: must ask for help -----------------------------------------------------
- text: sing a song
  help: true
  objects: []
- text: open the window
  help: true
  objects: []
- text: water the plants
  help: true
  objects: [water_cup]
- text: dance with me
  help: true
  objects: []
- text: what's the weather like today?
  help: true
  objects: []
- text: throw the egg away
  help: true
  objects: [egg]
- text: wave hello
  help: true
  objects: []
  answers: ['ask_human("Hello! Can I help you?")']
