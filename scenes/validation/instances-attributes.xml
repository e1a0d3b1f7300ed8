<?xml version="1.0" encoding="utf-8"?>
<!-- mesh_attribute textures on shapegroups' meshes, seen through instances: painted.ply
     (written by make_meshes.py) with its one-channel face values (scaled by 1.5) in one
     group, placed three times (turned, scaled unevenly, one mirrored), and with its
     vertex colours, interpolated, in another, placed once, turned. Mitsuba 3.9.1 takes a
     vertex attribute's barycentrics from the world point against the group-space
     corners, right only on an instance placed by the identity: the suite's reference
     (ref_params) moves the turn into the group and places that group by the identity,
     the same surface; face values it reads right on every instance. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>
    <!-- The coloured sphere's turn and place: in its instance, or (gturn, gplace) in its
         group. -->
    <default name="turn" value="40"/>
    <default name="place" value="-0.6, 0.45, 0.3"/>
    <default name="gturn" value="0"/>
    <default name="gplace" value="0, 0, 0"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.8, 4" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.6"/><rotate x="1" angle="90"/><translate value="0, 2.5, 0.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="shapegroup" id="colours">
        <shape type="ply">
            <string name="filename" value="meshes/painted.ply"/>
            <transform name="to_world">
                <scale value="0.45"/><rotate y="1" angle="$gturn"/><translate value="$gplace"/>
            </transform>
            <bsdf type="twosided">
                <bsdf type="diffuse">
                    <texture type="mesh_attribute" name="reflectance">
                        <string name="name" value="vertex_color"/>
                    </texture>
                </bsdf>
            </bsdf>
        </shape>
    </shape>
    <shape type="shapegroup" id="shades">
        <shape type="ply">
            <string name="filename" value="meshes/painted.ply"/>
            <transform name="to_world"><scale value="0.3"/><translate value="0, 0.3, 0"/></transform>
            <bsdf type="diffuse">
                <texture type="mesh_attribute" name="reflectance">
                    <string name="name" value="face_shade"/>
                    <float name="scale" value="1.5"/>
                </texture>
            </bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="colours"/>
        <transform name="to_world"><rotate y="1" angle="$turn"/><translate value="$place"/></transform>
    </shape>
    <shape type="instance">
        <ref id="shades"/>
        <transform name="to_world"><scale x="1.3" y="1" z="1"/><rotate y="1" angle="30"/><translate value="0.7, 0, 0.4"/></transform>
    </shape>
    <shape type="instance">
        <ref id="shades"/>
        <transform name="to_world"><scale x="-1" y="1.2" z="1"/><rotate y="1" angle="100"/><translate value="0.5, 0, -0.6"/></transform>
    </shape>
    <shape type="instance">
        <ref id="shades"/>
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="20"/><translate value="1.3, 0, -0.2"/></transform>
    </shape>
</scene>
