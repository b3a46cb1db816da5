name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.51482153451756, 0.6520959938955114, 0.2780835209393604]
          orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.09303597349491577, 0.8931424471153309, 0.3280835209393603]
          orientation: [0, 0, 0.3209075858451592, 0.9471105116864831]
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2395847615937155, 0.9708754513386784]
          position: [0.9171375757370918, 1.052186827309523, 0.3280835209393603]
    - primitive_poses:
        - position: [0.8235718636887592, 0.5974727816150892, 0.3780835209393604]
          orientation: [0, 0, 0.0452846951017442, 0.9989741219819172]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.8888282593377009, 0.4582404667886861]
          position: [0.2922178550517973, 0.626675336713404, 0.3780835209393604]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4782854031069272, 0.8782044597784984]
          position: [0.5894679663805837, 0.4845471993380002, 0.3780835209393604]
    - primitive_poses:
        - orientation: [0, 0, 0.3225249829871572, 0.946560951734823]
          position: [0.6162550967790744, 1.013174335029041, 0.3780835209393604]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4058230456342398, 1.751025757802824, -0.1719164790606397]
          orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.2322056515753927, 1.116266447877417, -0.1719164790606397]
          orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.604812853271121, 0.5458604408512968, -0.1719164790606397]
          orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
    - primitive_poses:
        - orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
          position: [0.9667841560614879, -0.0888988690741107, -0.1719164790606397]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3814965434460912, 0.9243702652826327]
          position: [0.6863036008478639, 0.831063444364357, 0.1780835209393603]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top