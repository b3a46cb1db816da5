fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7279090981612404, 0.5931222103302001, 0.3813279502241242]
          orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.4271789175075519, 0.7559750917833535, 0.4313279502241241]
          orientation: [0, 0, 0.4492163565511378, 0.8934230045207706]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.7140463124166125, 0.7000984671631824]
          position: [1.104934259326874, 0.7055659379773911, 0.4313279502241241]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.9477786488800564, 0.4539430918646677, 0.4813279502241242]
          orientation: [0, 0, 0.4831618635028849, 0.8755310466547829]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.4461643024768865, 0.7020622414013542, 0.4813279502241242]
          orientation: [0, 0, 0.3479633549877016, 0.9375081352104112]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.7848404277178678, 0.6196979127120198]
          position: [0.7400359521658814, 0.2659037070533544, 0.4813279502241242]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6904226673378413, 0.8823693835339652, 0.4813279502241242]
          orientation: [0, 0, 0.008151083336628997, 0.9999667793684145]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8264168818520138, 1.620443842671502, -0.06867204977587588]
          orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
    - primitive_poses:
        - position: [0.05292712827496243, 1.160320379771257, -0.06867204977587588]
          orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
          position: [1.695538978441364, 0.1594076414704046, -0.06867204977587588]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
          position: [0.9220492248643126, -0.3007158214298397, -0.06867204977587588]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2651102982439035, 0.9642180924277601]
          position: [0.8742330533581633, 0.659864010620831, 0.2813279502241241]
      id: table_top
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]