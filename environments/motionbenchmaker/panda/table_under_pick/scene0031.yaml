world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
          position: [0.7958279148389195, -0.4709190791390568, 0.3125029653979434]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.8671361155359691, -0.05859458953447293, 0.3625029653979434]
          orientation: [0, 0, -0.2766833812240375, 0.9609611368595683]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.4069216657527126, 0.9134630577867053]
          position: [1.164312409782652, -0.706433451375273, 0.3625029653979434]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3718542846442016, 0.9282911132784527]
          position: [0.9625282789677421, -0.7210219851120743, 0.4125029653979434]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6816219964853802, -0.1633281276873128, 0.4125029653979434]
          orientation: [0, 0, -0.7352337172141321, 0.6778136772531886]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.05213131955278716, 0.9986402382848816]
          position: [0.5507403262448286, -0.6013535073800407, 0.4125029653979434]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [1.105909218562473, -0.3773233664186728, 0.4125029653979434]
          orientation: [0, 0, 0.02081917782919333, 0.9997832574285871]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
          position: [1.831038430528666, -0.1290898918448801, -0.1374970346020567]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
          position: [1.080128932574023, 0.3670299786315057, -0.1374970346020567]
    - id: table_leg_right_back
      primitive_poses:
        - position: [0.8939231196288271, -1.547474499092539, -0.1374970346020567]
          orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.1430136216741837, -1.051354628616154, -0.1374970346020567]
          orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2877986391417876, 0.9576909435241283]
          position: [0.9870260261014253, -0.5902222602305169, 0.2125029653979433]
      id: table_top
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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