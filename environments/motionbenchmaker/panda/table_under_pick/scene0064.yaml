fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.1733081302911906, -0.8621936409161346, 0.3891032165466622]
          orientation: [0, 0, -0.6844875953923953, 0.7290245069638854]
    - id: Cube
      primitive_poses:
        - orientation: [-0, -0, -0.9499578832505238, 0.3123780082691227]
          position: [0.5207927306274085, -0.8649443678811585, 0.4391032165466622]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1014540431764998, 0.9948402269325164]
          position: [0.157068147282089, -1.35497579256935, 0.4391032165466622]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-0.09966890146716223, -1.157996689802116, 0.4891032165466622]
          orientation: [0, 0, -0.394246633486464, 0.9190046746260813]
    - primitive_poses:
        - orientation: [0, 0, -0.8159478153622931, 0.5781255595504325]
          position: [0.4134779902855382, -0.7832293039897089, 0.4891032165466622]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [-0.1142246126965685, -0.7232022132879335, 0.4891032165466622]
          orientation: [0, 0, -0.2930942136047906, 0.9560835643140139]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [0.2718799516976728, -1.104116656598385, 0.4891032165466622]
          orientation: [0, 0, -0.5165455922177098, 0.8562596867542318]
    - primitive_poses:
        - position: [1.047574897884275, -1.501266204658784, -0.06089678345333782]
          orientation: [0, 0, -0.6844875953923953, 0.7290245069638855]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.9909167807271898, -0.6030513875018778, -0.06089678345333782]
          orientation: [0, 0, -0.6844875953923953, 0.7290245069638855]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.6844875953923953, 0.7290245069638855]
          position: [-0.6490530900787691, -1.608287092622168, -0.06089678345333782]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.6844875953923953, 0.7290245069638855]
          position: [-0.7057112072358546, -0.7100722754652613, -0.06089678345333782]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.6844875953923953, 0.7290245069638855]
          position: [0.1709318453242104, -1.105669240062022, 0.2891032165466622]