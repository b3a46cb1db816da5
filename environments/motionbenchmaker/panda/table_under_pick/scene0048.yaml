name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.221998287392938, 0.8029943281963655, 0.378066407829073]
          orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.2455796996515646, 0.9693764032196406]
          position: [-0.1168148394073243, 0.9444889828196974, 0.4280664078290729]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - position: [0.4373645848931486, 1.201129661939842, 0.4280664078290729]
          orientation: [0, 0, 0.5936224895137944, 0.8047436485884465]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.5029196164046315, 1.02763593062274, 0.4780664078290729]
          orientation: [0, 0, 0.281151713929753, 0.9596633335469071]
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.04951981985514364, 0.8186871365466275, 0.4780664078290729]
          orientation: [0, 0, 0.9766437016071388, 0.2148652603635728]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.2649262478723871, 0.5438648521375471, 0.4780664078290729]
          orientation: [0, 0, 0.5078726780603776, 0.8614321464165242]
    - primitive_poses:
        - position: [0.1952746436941226, 1.059141756244531, 0.4780664078290729]
          orientation: [0, 0, 0.964275734648177, 0.2649005616617652]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
          position: [-0.2790407113452842, 1.770044156438427, -0.07193359217092712]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.6346367441827857, 0.9432724458494449, -0.07193359217092712]
          orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.282639186433903, 1.098362761078702, -0.07193359217092712]
          orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
          position: [0.9270431535964015, 0.2715910504897202, -0.07193359217092712]
    - id: table_top
      primitive_poses:
        - position: [0.3240012211255587, 1.020817603464073, 0.2780664078290729]
          orientation: [0, 0, 0.5499514964281944, 0.8351965945670454]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]