robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
          position: [0.3303417920612431, 0.5242931071193443, -0.3724308741396425]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
          position: [0.4721958055183479, 0.4065622106652279, -0.4824308741396426]
    - primitive_poses:
        - position: [0.6957211835689874, 0.6758880456074381, -0.1224308741396425]
          orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitive_poses:
        - position: [0.5360601992471021, 0.4835124492201451, 0.4275691258603576]
          orientation: [-0.1627610560041481, 0.346597259029124, 0.392666359654916, 0.8361771993287482]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [0.2486704274677085, 0.1372363757230176, -0.2224308741396426]
          orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
          position: [0.7415216404605584, 0.1830368326145884, -0.1224308741396425]
    - primitive_poses:
        - position: [0.2028699705761377, 0.6300875887158673, -0.1224308741396425]
          orientation: [0, 0, 0.425062385252129, 0.9051640562040512]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right