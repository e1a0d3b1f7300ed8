<?xml version="1.0" encoding="utf-8"?>
<!-- Mesh attributes (mesh_attribute textures) of painted.ply (written by make_meshes.py):
     its vertex colours, interpolated, as a diffuse reflectance, shared by the floor
     (which has no attributes: black); and, on a second copy, its one-channel face values
     (scaled by 1.5) as a grey reflectance. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.8, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
    <bsdf type="twosided" id="painted">
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="vertex_color"/>
            </texture>
        </bsdf>
    </bsdf>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <ref id="painted"/>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.6"/><rotate x="1" angle="90"/><translate value="0, 2.5, 0.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/painted.ply"/>
        <transform name="to_world"><scale value="0.6"/><translate value="-0.7, 0.6, 0"/></transform>
        <ref id="painted"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/painted.ply"/>
        <transform name="to_world"><scale value="0.5"/><rotate y="1" angle="40"/><translate value="0.7, 0.5, 0"/></transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="face_shade"/>
                <float name="scale" value="1.5"/>
            </texture>
        </bsdf>
    </shape>
</scene>
