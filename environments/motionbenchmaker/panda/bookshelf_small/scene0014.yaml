fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.9952161868408229, 0.523695540897397, 0.02197798146657637]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9908954226155856, -0.001132230293564962, 0.02197798146657637]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.7459081095500855, 0.07187413411244314, 0.02197798146657637]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [1.115938492727501, 0.4915925293347926, -0.0580220185334237]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
    - primitive_poses:
        - position: [1.115938492727501, 0.4915925293347926, 0.2419779814665763]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [1.30265862794337, 0.02776541595636184, 0.09197798146657621]
          orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.1901917101809888, 0.9817469701396744]
          position: [0.9292183575116325, 0.9554196427132233, 0.09197798146657621]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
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