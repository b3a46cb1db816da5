robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.6429110945440619, -0.5407784019279538, 0.3387496592234155]
          orientation: [0, 0, -0.3989118486013522, 0.9169892785880606]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.8526770321941846, -0.2608038254900629, 0.3887496592234154]
          orientation: [0, 0, -0.7881839167127902, 0.6154397723866125]
    - primitive_poses:
        - position: [0.8374449461703186, -0.8933989171766387, 0.3887496592234154]
          orientation: [0, 0, -0.8348604082929719, 0.5504617140772756]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.5901017181572572, -0.929218127838233, 0.4387496592234155]
          orientation: [0, 0, -0.5408344669288168, 0.8411290503732601]
      id: Object2
    - primitive_poses:
        - position: [0.5873249733862432, -0.2494786044720341, 0.4387496592234155]
          orientation: [0, 0, -0.8362967558998736, 0.5482770614127013]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.1354206500284746, 0.9907881950981579]
          position: [0.2727228255660703, -0.4903894075527419, 0.4387496592234155]
    - primitive_poses:
        - orientation: [0, 0, 0.1473991714925351, 0.989077087108641]
          position: [0.9966770152065415, -0.5174926565879432, 0.4387496592234155]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.3989118486013522, 0.9169892785880607]
          position: [1.690478823116363, -0.4275934911748632, -0.1112503407765846]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.3989118486013522, 0.9169892785880607]
          position: [1.07691401643455, 0.2308427077096673, -0.1112503407765846]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.3989118486013522, 0.9169892785880607]
          position: [0.4467660030011391, -1.586549237129399, -0.1112503407765846]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, -0.3989118486013522, 0.9169892785880607]
          position: [-0.1667988036806742, -0.9281130382448687, -0.1112503407765846]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3989118486013522, 0.9169892785880607]
          position: [0.7618400097178447, -0.6778532647098662, 0.2387496592234154]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]