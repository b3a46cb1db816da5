robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
          position: [0.0101483548694542, -0.5620279433155138, -0.3749603161430772]
      id: Can1
    - primitive_poses:
        - position: [0.09345131155881571, -0.5373653889818233, -0.4849603161430773]
          orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
          position: [0.1928088825825101, -0.8729664513762553, -0.1249603161430772]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitive_poses:
        - orientation: [0.2291269105404446, 0.3067925686588224, -0.5527761497111509, 0.7401470847017018]
          position: [0.121839188994157, -0.6332514068088039, 0.4250396838569229]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.005906259464878771, -0.2017643265873913, -0.2249603161430773]
          orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [-0.2421497508356164, -0.6367229600055178, -0.1249603161430772]
          orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
    - primitive_poses:
        - position: [0.4290523739532478, -0.4380078179581288, -0.1249603161430772]
          orientation: [0, 0, -0.5983816615031694, 0.8012112001068796]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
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