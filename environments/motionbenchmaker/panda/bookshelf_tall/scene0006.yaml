name: ""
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7753421017700766, -0.8547146250166635, 0.6799999999999999]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can2
      primitive_poses:
        - position: [0.5744072722908135, -0.7905906640005227, 0.6799999999999999]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6936811277102626, -0.2892092983312693, 0.6799999999999999]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8820053624702823, -0.7090617968918949, 0.08000000000000007]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5897947612858944, -0.7695784497183097, 0.08000000000000007]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3325096732065507, -0.7824029569637247, 0.08000000000000007]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9728294774660419, -0.5850379378403398, 0.3800000000000001]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8608712633280754, -0.3994129503568492, 0.3800000000000001]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5746893377369544, -0.4516972123465156, 0.3800000000000001]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9901893123604779, -0.7305865487363598, 0]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9901893123604779, -0.7305865487363598, 0.3]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9901893123604779, -0.7305865487363598, 0.6000000000000001]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9901893123604779, -0.7305865487363598, 0.9000000000000001]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.6947755638277247, -1.133985504086801, 0.12]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.285603060893231, -0.3271875933859186, 0.12]
          orientation: [0, 0, -0.3108070859062882, 0.9504730166345813]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]