<?xml version="1.0" encoding="utf-8"?>
<!-- Textures without uvs: a floor whose reflectance is looked up in a volume grid (the
     smoke.vol density, stretched over the floor and rotated so that its cells cross the
     view), a roughconductor sphere whose roughness is the same grid's value (nested twice:
     gptrace reads no top-level volumes), a sphere
     and a lamp with rawconstant values (taken as given: a 3-vector reflectance, a
     radiance), and a constvolume texture on a cube. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 3.5" target="0, 0.5, 0" up="0, 1, 0"/>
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
            <scale value="2"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="gridvolume" name="volume">
                    <string name="filename" value="volumes/smoke.vol"/>
                    <transform name="to_world">
                        <translate value="-0.5, -0.5, -0.5"/><scale x="4" y="2" z="4"/>
                        <rotate y="1" angle="25"/>
                    </transform>
                </volume>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="metal">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <texture type="volume" name="alpha">
                <volume type="gridvolume" name="volume">
                    <string name="filename" value="volumes/smoke.vol"/>
                    <transform name="to_world">
                        <translate value="-0.5, -0.5, -0.5"/><scale x="4" y="2" z="4"/>
                        <rotate y="1" angle="25"/>
                    </transform>
                </volume>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0.6" y="0.4" z="-0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse">
            <texture type="rawconstant" name="reflectance">
                <vector name="value" x="0.2" y="0.5" z="0.8"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.25"/><translate value="0.1, 0.25, 0.6"/></transform>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="constvolume" name="volume"><rgb name="value" value="0.7, 0.3, 0.2"/></volume>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="0, 2.2, 0.3"/>
        </transform>
        <emitter type="area">
            <texture type="rawconstant" name="radiance"><float name="value" value="8"/></texture>
        </emitter>
    </shape>
</scene>
