# The Hinst task graph (paper: Experimental Section "Task Planning and Task Graph", Fig. 6B, S2).
# Read and written by hinst.tasks.graph (TaskGraph.load / save); the planner adds tasks it learns
# from a human or an LLM, so this file is rewritten: keep notes in `description`, not in comments.
#
# tasks: name, aliases (words and phrases a command may use), and either `calls` (a leaf task: the
#   action-model-library primitives that realise it, with $placeholders) or plan relations.
#   Optional: for_each (repeat the task for every object it is about), ask {question, choices}
#   (ask the human, e.g. the food preference), params (default values of placeholders), bind
#   (object category -> placeholder a named object fills, e.g. {container: target}),
#   default_objects, holding (the object must be in the hand), about + specializes (a more
#   specific version of a task for these objects), internal (only reached through plan relations).
# objects: name, aliases, category; optional fixed (furniture or a person: never picked up),
#   skill (the learned skill that uses this tool), home (where tidying puts it), vessel (the
#   empty container it is), catalog (its name in data/objects.yaml, when it is there).
# relations: {from, relation, to, order, args}; relation is one of
#   plan   task -> subtask: the task invokes the subtask (in `order`; args bind its placeholders)
#   before object -> task: run the task before the object is handled (e.g. cake -> locate)
#   tool   object -> object: the tool needed to manipulate the object (e.g. cake -> tongs)
# Placeholders: $object $tool $target $source $person $surface $home.
version: 1
skills: [tongs_pick]
rest: table
default_task: deliver

tasks:
- name: serve_breakfast
  description: >-
    Breakfast service (paper 2.4 and Experimental Section, Fig. 6B): ask the human's food
    preference, then for each chosen food locate it, pick it up (cake and bread with the
    tongs, egg and orange by hand), transport it to the human and set it on the plate.
  aliases: [breakfast, morning meal, breakfast service, serve, hungry, make breakfast,
    prepare breakfast]
  for_each: true
  ask:
    question: What would you like for breakfast?
    choices: [cake, egg, orange, bread]
  params: {person: human, surface: plate}
  bind: {person: person, dishware: surface}

- name: pour_water
  description: >-
    Pour water into a cup (paper 2.4, Fig. 6A): locate the cup, pick up the pitcher, pour,
    put the pitcher back on the table.
  aliases: [pour, pour a drink, fill, fill up]
  params: {source: pitcher, target: cup}
  bind: {container: target, kitchenware: source}

- name: pour_liquid
  description: The pouring step of pour_water (the pour primitive with the held source).
  internal: true
  calls: ['pour($source, $target)']

- name: deliver_medicine
  description: >-
    Deliver a box of medicine to the human (paper 2.4, Fig. 6A): the delivery of the medicine
    box; chosen instead of deliver when a command asks for medicine.
  aliases: [medicine delivery, medicine time]
  default_objects: [medicine_box]
  about: [medicine_box]
  specializes: deliver

- name: deliver
  description: >-
    Bring objects to the human: for each, pick it up, transport it to the person, hand
    it over. The default task for a command that names objects but no verb.
  aliases: [bring, fetch, get, give, hand, pass, bring over]
  for_each: true
  params: {person: human}
  bind: {person: person}

- name: pick_up
  description: Pick up an object; with a tool relation the tool's learned skill picks
    it.
  aliases: [pick, grab, grasp, lift, take, pick out]
  calls: ['pick($object, tool=$tool)']

- name: transport
  description: >-
    Carry the held object to a target (approach with the mobile base, move the hand).
  aliases: [carry, move, transfer]
  holding: true
  params: {target: human}
  bind: {person: target, furniture: target, dishware: target}
  calls: [approach($target), move_hand($target)]

- name: locate
  description: Visual locating (RGB-D camera and VLM; SPEC 8) of an object.
  aliases: [find, look for, search, search for, where, spot, detect, see]
  bind: {furniture: object, person: object}
  calls: [visual_locate($object)]

- name: approach
  description: Drive the mobile base (AGV) close to a far target (SPEC 8).
  aliases: [go to, come, come here, come to, drive to, get close to, move to]
  params: {object: human}
  bind: {furniture: object, person: object}
  calls: [approach($object)]

- name: place
  description: Put the held object down on a target (release with tactile feedback, SPEC
    4).
  aliases: [put, put down, set, set down, lay, leave, drop off]
  params: {target: table}
  bind: {dishware: target, furniture: target, person: target, container: target}
  calls: ['place($object, $target)']

- name: hand_over
  description: Hand the held object to a person.
  aliases: [hand over, pass over]
  params: {person: human}
  bind: {person: person}
  calls: ['hand_over($object, $person)']

- name: tidy_table
  description: >-
    Tidy or sort the objects on a table: pick each up and put it where it belongs (its
    home). The paper did this zero-shot with an LLM/VLM (Discussion, Movie S7); here it
    is a graph task over the table's usual objects.
  aliases: [tidy, tidy up, tidy away, clean, clean up, clear, sort, sort out, organize,
    organise, arrange, put away]
  for_each: true
  params: {surface: table}
  bind: {furniture: surface}
  default_objects: [cup, plate, tray]

objects:
- name: cake
  description: A piece of cake; soft and without a skin, so it is picked with the tongs.
  aliases: [piece of cake, slice of cake, sponge cake, pastry, dessert]
  category: food

- name: egg
  description: A boiled egg; has a shell, picked by hand (fragile, slippery).
  aliases: [boiled egg]
  category: food
  catalog: egg

- name: orange
  description: An orange; has a skin, picked by hand.
  aliases: [mandarin, tangerine, clementine]
  category: food
  catalog: orange

- name: bread
  description: A slice of bread or toast; no skin, picked with the tongs like the cake.
  aliases: [toast, bun, slice of bread, loaf]
  category: food

- name: tongs
  description: Food tongs, used through the skill learned by one-shot teaching (SPEC 6,
    7).
  aliases: [tong, food tongs, kitchen tongs, pincers]
  category: tool
  skill: tongs_pick
  home: drawer

- name: cup
  description: An empty paper cup (the calibration cup of the one-object learning).
  aliases: [mug, glass, paper cup, empty cup, tumbler, beaker]
  category: container
  home: shelf
  catalog: paper_cup_empty

- name: water_cup
  description: A cup of water (paper Fig. 6C iv); it is a cup, so pouring fills the cup.
  aliases: [cup of water, glass of water, mug of water, water, drink, drink of water,
    water glass]
  category: container
  home: shelf
  vessel: cup
  catalog: paper_cup_water

- name: pitcher
  description: The water pitcher poured from.
  aliases: [jug, kettle, carafe, water jug, water bottle, bottle of water, bottle]
  category: kitchenware
  home: table

- name: medicine_box
  description: A box of medicine (paper 2.4).
  aliases: [medicine, box of medicine, medicine box, pill, pills, pill box, medication,
    meds, tablet, drug, capsule]
  category: medicine
  home: shelf
  catalog: medicine_box

- name: tray
  description: A serving tray (paper Fig. 6C ii, the cake is released onto a tray).
  aliases: [serving tray, platter]
  category: dishware
  home: shelf

- name: plate
  description: The breakfast plate in front of the human.
  aliases: [dish, saucer, breakfast plate]
  category: dishware
  home: shelf

- name: table
  description: The table the objects stand on.
  aliases: [desk, dining table, kitchen table, counter, worktop]
  category: furniture
  fixed: true

- name: shelf
  description: Where cups, plates and trays belong.
  aliases: [cupboard, cabinet, rack, sideboard]
  category: furniture
  fixed: true

- name: drawer
  description: Where the tongs belong.
  aliases: [kitchen drawer]
  category: furniture
  fixed: true

- name: human
  description: The person served.
  aliases: [person, user, guest, patient, grandma, grandpa, grandmother, grandfather]
  category: person
  fixed: true

relations:
# plan: serve_breakfast
- {from: serve_breakfast, relation: plan, to: pick_up, order: 1}
- {from: serve_breakfast, relation: plan, to: transport, order: 2, args: {target: $person}}
- {from: serve_breakfast, relation: plan, to: place, order: 3, args: {target: $surface}}
# plan: pour_water
- {from: pour_water, relation: plan, to: locate, order: 1, args: {object: $target}}
- {from: pour_water, relation: plan, to: pick_up, order: 2, args: {object: $source}}
- {from: pour_water, relation: plan, to: pour_liquid, order: 3}
- {from: pour_water, relation: plan, to: place, order: 4, args: {object: $source, target: table}}
# plan: deliver_medicine
- {from: deliver_medicine, relation: plan, to: deliver, order: 1}
# plan: deliver
- {from: deliver, relation: plan, to: pick_up, order: 1}
- {from: deliver, relation: plan, to: transport, order: 2, args: {target: $person}}
- {from: deliver, relation: plan, to: hand_over, order: 3}
# plan: tidy_table
- {from: tidy_table, relation: plan, to: pick_up, order: 1}
- {from: tidy_table, relation: plan, to: place, order: 2, args: {target: $home}}
# before
- {from: cake, relation: before, to: locate, order: 1}
- {from: cake, relation: before, to: approach, order: 2}
- {from: egg, relation: before, to: locate, order: 1}
- {from: egg, relation: before, to: approach, order: 2}
- {from: orange, relation: before, to: locate, order: 1}
- {from: orange, relation: before, to: approach, order: 2}
- {from: bread, relation: before, to: locate, order: 1}
- {from: bread, relation: before, to: approach, order: 2}
- {from: tongs, relation: before, to: locate, order: 1}
- {from: tongs, relation: before, to: approach, order: 2}
- {from: cup, relation: before, to: locate, order: 1}
- {from: cup, relation: before, to: approach, order: 2}
- {from: water_cup, relation: before, to: locate, order: 1}
- {from: water_cup, relation: before, to: approach, order: 2}
- {from: pitcher, relation: before, to: locate, order: 1}
- {from: pitcher, relation: before, to: approach, order: 2}
- {from: medicine_box, relation: before, to: locate, order: 1}
- {from: medicine_box, relation: before, to: approach, order: 2}
- {from: tray, relation: before, to: locate, order: 1}
- {from: tray, relation: before, to: approach, order: 2}
- {from: plate, relation: before, to: locate, order: 1}
- {from: plate, relation: before, to: approach, order: 2}
# tool
- {from: cake, relation: tool, to: tongs}
- {from: bread, relation: tool, to: tongs}
