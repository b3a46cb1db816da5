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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
          position: [0.7394887246866061, -0.4411095005161054, 0.3793317607997106]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [0.9026321296907329, -0.1867414425341782, 0.4293317607997106]
          orientation: [0, 0, -0.7733055789605716, 0.6340335019133099]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [1.173268145395708, -0.7685117282742771, 0.4293317607997106]
          orientation: [0, 0, 0.2057256375895068, 0.978609708739082]
    - id: Object2
      primitive_poses:
        - orientation: [-0, -0, -0.8937179812321774, 0.4486292121811524]
          position: [0.8736554366292533, -0.8185682637322504, 0.4793317607997106]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.6901711573087227, -0.1852446721572846, 0.4793317607997106]
          orientation: [0, 0, -0.303282775372538, 0.9529006024566942]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.4298853563048948, -0.500937269647907, 0.4793317607997106]
          orientation: [0, 0, 0.1630787327088615, 0.9866130583658782]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [1.009042010988004, -0.4821048371907658, 0.4793317607997106]
          orientation: [-0, -0, -0.8819692286617343, 0.4713069909239893]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [1.81101544170571, -0.2010088812135926, -0.07066823920028945]
          orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitive_poses:
        - position: [1.103027151460996, 0.3546462104362256, -0.07066823920028945]
          orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
          position: [0.7614447130338313, -1.538320096120273, -0.07066823920028945]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [0.05345642278911794, -0.982665004470455, -0.07066823920028945]
          orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.9322359322474139, -0.5918369428420238, 0.2793317607997106]
          orientation: [0, 0, -0.326608591568364, 0.9451596838173588]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda