fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
          position: [0.5887447626626602, -0.1114256545186032, -0.3740527934054926]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
          position: [0.5834724589810669, -0.1476045099516333, -0.4840527934054927]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitive_poses:
        - position: [0.9298141669701678, -0.1980764953216609, -0.1240527934054926]
          orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0.02768139600266385, 0.3819091012707486, -0.06678227129624384, 0.9213681712119361]
          position: [0.6824272326922386, -0.1620250772002126, 0.4259472065945075]
      id: side_cap
    - id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [0.237130750991966, -0.09713252458160571, -0.2240527934054927]
          orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
    - primitive_poses:
        - orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
          position: [0.5330004736110393, -0.4939462179407343, -0.1240527934054926]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.6339444443510945, 0.1987371980374676, -0.1240527934054926]
          orientation: [0, 0, -0.07229198741313872, 0.9973835112712955]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right