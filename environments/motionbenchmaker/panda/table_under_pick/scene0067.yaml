robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.09668242502095852, -0.9201537113514311, 0.3832519878304205]
          orientation: [0, 0, -0.6691200629522707, 0.7431543186678993]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.5194032956057053, -0.8001344268307587, 0.4332519878304204]
          orientation: [0, 0, -0.5899968199854714, 0.8074055687243131]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [-0, -0, -0.9960646574177253, 0.08862955626262416]
          position: [0.1929650341078397, -1.354295891067784, 0.4332519878304204]
    - primitive_poses:
        - orientation: [-0, -0, -0.9942255464275465, 0.1073105904878308]
          position: [-0.04553927023398696, -1.133192797884386, 0.4832519878304204]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.8468118526520587, 0.5318925513747945]
          position: [0.3624823262102794, -0.6740793262856979, 0.4832519878304204]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.1885716771968463, -0.7239802924926404, 0.4832519878304204]
          orientation: [0, 0, -0.5537963836140859, 0.8326521275394427]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.8053270047424973, 0.5928308489210711]
          position: [0.3945244722971223, -1.043197626898285, 0.4832519878304204]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.045015507128769, -1.511166466792771, -0.0667480121695796]
          orientation: [0, 0, -0.6691200629522706, 0.7431543186678993]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6691200629522706, 0.7431543186678993]
          position: [0.9509144926902195, -0.6160994307102008, -0.0667480121695796]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6691200629522706, 0.7431543186678993]
          position: [-0.6456666721383074, -1.688912827398919, -0.0667480121695796]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.7397676865768565, -0.7938457913163492, -0.0667480121695796]
          orientation: [0, 0, -0.6691200629522706, 0.7431543186678993]
    - primitive_poses:
        - position: [0.1526239102759561, -1.15250612905456, 0.2832519878304204]
          orientation: [0, 0, -0.6691200629522706, 0.7431543186678993]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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