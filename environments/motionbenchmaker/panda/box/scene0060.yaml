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
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
          position: [0.1936641365464947, -0.5823444637787817, -0.3807960515324215]
      id: Can1
    - primitive_poses:
        - position: [0.2173570549075853, -0.5753314777521381, -0.4907960515324216]
          orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
          position: [0.3166950187017064, -0.9109383444119812, -0.1307960515324215]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      primitive_poses:
        - orientation: [0.2291358724231107, 0.3067858753055412, -0.5527977705455726, 0.7401309367684595]
          position: [0.2457393302773342, -0.6712191539406647, 0.4192039484675786]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
          position: [0.1180190911134641, -0.2397246110922947, -0.2307960515324216]
      id: side_front
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
          position: [-0.1182498117522581, -0.6746694415462593, -0.1307960515324215]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.5529639215674287, -0.4759935139580169, -0.1307960515324215]
          orientation: [0, 0, -0.5984050661142963, 0.8011937199259269]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]