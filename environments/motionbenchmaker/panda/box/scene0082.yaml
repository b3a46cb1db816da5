name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
          position: [0.6146183233294087, 0.1640980576472846, -0.3930005265070607]
    - primitive_poses:
        - position: [0.6162992829252842, 0.108537815702314, -0.5030005265070607]
          orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [0.9661392068902478, 0.119122124852582, -0.1430005265070607]
          orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.7162535469152739, 0.111561904030962, 0.4069994734929394]
          orientation: [-0.005790445298737664, 0.3828671989885389, 0.01396963826640626, 0.9236796132256133]
      id: side_cap
    - primitive_poses:
        - position: [0.2664593589603206, 0.09795350655204609, -0.2430005265070608]
          orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - position: [0.6268835920755522, -0.2413021082626496, -0.1430005265070607]
          orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.6057149737750163, 0.4583777396672777, -0.1430005265070607]
          orientation: [0, 0, 0.01512217081149116, 0.9998856534374059]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]