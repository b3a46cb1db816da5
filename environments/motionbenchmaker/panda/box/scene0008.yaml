fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4858316532082066, 0.8740524038871932]
          position: [0.3201731930487906, -0.5148048803751282, -0.4028430091497459]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4858316532082065, 0.8740524038871932]
          position: [0.3097645000918941, -0.5212751674629386, -0.512843009149746]
    - id: side_back
      primitive_poses:
        - position: [0.4945418234105807, -0.8185247945227239, -0.1528430091497459]
          orientation: [0, 0, -0.4858316532082065, 0.8740524038871932]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0.1860302761664153, 0.3346842656408192, -0.448804112735686, 0.8074367139741954]
          position: [0.3625580210400903, -0.6062036323371629, 0.3971569908502542]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
    - id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.4858316532082065, 0.8740524038871932]
          position: [0.1249871767732074, -0.2240255404031531, -0.2528430091497459]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.01251487303210864, -0.7060524907816252, -0.1528430091497459]
          orientation: [0, 0, -0.4858316532082065, 0.8740524038871932]
    - primitive_poses:
        - orientation: [0, 0, -0.4858316532082065, 0.8740524038871932]
          position: [0.6070141271516797, -0.3364978441442519, -0.1528430091497459]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]